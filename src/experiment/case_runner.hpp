#pragma once
// Runs one case file on the simulator and writes its results directory.
//
// Inputs : the case YAML and RunOptions (output directory, controller selection, cycle and seed
//          overrides, where learned state comes from, parallelism, progress).
// Work   : everything that can be wrong with the input (YAML, model files, reachability, joint
//          limits, learned-state files) is checked before anything runs. Each controller is an
//          independent job (own plant, own controller, cycles in sequence, learned state carried
//          across cycles); jobs run on `jobs` threads; every job is deterministic and outputs are
//          written afterwards in the case file's controller order, so results do not depend on
//          the thread count.
// Output : <out>/metrics.csv, timeseries_<controller>_c<cycle>.csv, learned_<controller>.txt (after
//          the reported cycle: the paper's count; what later cases load) and, for long runs,
//          learned_<controller>_final.txt, manifest.json. Written to a temporary sibling and
//          renamed on success: a failed run leaves no half-written <out>.
// Live   : with RunOptions::monitor (run_monitor.hpp) every sample and cycle is shown to it as it
//          is made, and it may stop the run: then the completed cycles are written as above,
//          learned_<controller>.txt holds the state after the last completed cycle (or the initial
//          state), and manifest.json says "stopped_early": true with "completed_cycles".
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "experiment/case_config.hpp"
#include "experiment/metrics.hpp"
#include "experiment/reference.hpp"
#include "experiment/run_monitor.hpp"
#include "plant/plant_options.hpp"

namespace armbench::experiment {

struct RunOptions {
  std::filesystem::path out;
  std::vector<std::string> controllers;                    ///< empty: every controller of the case
  std::optional<int> cycles;                               ///< override: run exactly N cycles (no long run)
  std::optional<std::uint64_t> seed;                       ///< override of the case's seed
  std::optional<std::filesystem::path> initial_state_dir;  ///< override of initial_state_from
  std::optional<std::filesystem::path> actuators;          ///< override of the case's model.actuators
  Overrides overrides;  ///< --set KEY=VALUE edits of the case and actuator files (overrides.hpp)
  bool quiet = false;
  int jobs = 2;
  std::vector<std::string> argv;  ///< the program's argv as given, recorded in manifest.json
  /// When `out` lies in a staging tree that will be published elsewhere (reproduce): paths under
  /// `staged_root` are recorded in the manifest as under `published_root`.
  std::filesystem::path staged_root, published_root;
  /// Called with the staged directory, every number written, just before it is published (the
  /// renderings of `armbench run`).
  std::function<void(const std::filesystem::path& staged_dir)> before_publish;
  /// Sees every sample and cycle while the run goes on, and may stop it (run_monitor.hpp).
  RunMonitor* monitor = nullptr;
};

struct CaseResult {
  std::string case_name;
  std::filesystem::path dir;
  std::vector<MetricsRow> rows;
  std::map<std::string, int> reported_cycles;
  double wall_time_s = 0.0;
  double simulated_time_s = 0.0;
  bool stopped_early = false;  ///< the monitor stopped the run (only completed cycles are written)
};

CaseResult run_case(const std::filesystem::path& case_yaml, const RunOptions& options);

/// What one job of run_case does, for other runners (sweeps): every cycle of `run` (total_cycles())
/// in sequence on its own plant, the learned state carried across cycles; `load_state` (when set)
/// loads the initial learned state into the new controller; `after_cycle` sees each record;
/// `monitor` (run_monitor.hpp) sees every sample and may stop the cycles.
struct ControllerCycles {
  std::vector<CycleRecord> cycles;
  std::string learned_reported;  ///< after cycle run.cycles (what later cases load)
  std::string learned_final;     ///< after the last cycle, when a long run went beyond run.cycles
  std::string learned_last;      ///< with a monitor: after the last completed cycle (or the initial state)
  bool stopped = false;          ///< the monitor stopped it (the cycle in progress is not in `cycles`)
};
ControllerCycles run_controller_cycles(const model::RobotModel& robot, const model::ActuatorSet& actuators,
                                       const plant::PlantOptions& plant_options, const ReferenceTable& ref,
                                       const ControllerRun& run,
                                       const std::function<void(control::Controller&)>& load_state = {},
                                       const std::function<void(const CycleRecord&)>& after_cycle = {},
                                       RunMonitor* monitor = nullptr);

/// Reads and checks everything a run of `cfg` needs but the learned-state files: the model and
/// actuator files, the reference trajectory (reachability, joint limits), the construction of
/// every controller. Throws what run_case would throw, before any simulation step.
void validate_case_inputs(const CaseConfig& cfg);

}  // namespace armbench::experiment
