#pragma once
// The points of a sweep, prepared and run in process.
//
// prepare_sweep: every point's cases are read with their overrides (the sweep's `set`, the case
//   entry's `set`, the point's axis values, in that order) and checked as `armbench run` checks
//   them: case and actuator files, the controllers named, the reference (reachability, joint
//   limits), controller construction, where a learned state comes from. Any error is a
//   ConfigError before anything runs, naming the sweep file, the point and the override.
//   Shared, immutable: the robot model per URDF, the reference per case when no override of the
//   point changes it (only plant, controller and seed keys: then the case's own reference).
// run_point: the point's cases in order, each controller on its own plant (run_controller_cycles);
//   a case whose initial_state_from names an earlier case of the sweep starts from the learned
//   state that case saved in this point. Never throws for a simulation: a diverged controller is
//   recorded (status "diverged", class "unstable"), any other error as "failed" with its message,
//   and the other controllers go on.
// Output: the point's table rows (sweep_table.hpp) and its manifest (JSON).
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "experiment/case_config.hpp"
#include "experiment/reference.hpp"
#include "model/robot_model.hpp"
#include "sweep/sweep_spec.hpp"

namespace armbench::sweep {

struct PreparedCase {
  experiment::CaseConfig cfg;  ///< overrides applied
  model::ActuatorSet actuators;
  std::vector<experiment::ControllerRun> runs;  ///< the selection; no long run unless long_runs
  int chain_from = -1;                          ///< the earlier case entry whose learned state it loads
  std::shared_ptr<const model::RobotModel> robot;
  std::shared_ptr<const experiment::ReferenceTable> ref;
};

struct PreparedPoint {
  SweepPoint point;
  experiment::Overrides overrides;  ///< all of them, case-independent part (sweep set + point)
  std::vector<PreparedCase> cases;
};

struct PreparedSweep {
  SweepSpec spec;
  std::vector<std::string> columns;  ///< axis_columns(spec)
  std::vector<PreparedPoint> points;
  std::vector<std::filesystem::path> input_files;  ///< sweep file, case files, models (for --out and the manifest)
};

PreparedSweep prepare_sweep(const std::filesystem::path& sweep_file);

struct PointResult {
  std::string rows;  ///< the table rows of this point, each ending in '\n'
  nlohmann::json manifest;
  bool failed = false;  ///< a controller failed (not: diverged)
  double simulated_time_s = 0.0;
};

PointResult run_point(const PreparedSweep& sweep, const PreparedPoint& point);

}  // namespace armbench::sweep
