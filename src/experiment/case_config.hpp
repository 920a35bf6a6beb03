#pragma once
// A case file (experiments/caseN.yaml) read strictly into plain values.
//
// Input : the YAML path. Relative paths inside it (model files) are relative to the YAML file's
//         directory. Schema (every key checked; unknown keys, wrong types, non-finite numbers,
//         negative or zero rates and missing files are ConfigErrors naming file, line and field):
//   case: case1                       # name used in metrics.csv
//   description: "..."                # optional, free text
//   model: {urdf: PATH, actuators: PATH}
//   plant: {physics_dt: 0.0005, friction: true, gravity: true, actuators: true,
//           self_collision: false, encoder_noise_counts: 0.0}     # plant/plant_options_schema.hpp;
//                                     # all optional but physics_dt
//   control_rate_hz: 200
//   seed: 1                           # seeds the optional encoder noise
//   trajectory:                       # one of three kinds
//     {kind: joint_sine, centre_tool_mm: [x,y,z], amplitude: [6 values mm/deg], period_s, hold_s}
//     {kind: point_to_point, start_mm: [x,y,z], end_mm: [x,y,z], move_s, hold_s,
//      interpolation: joint_cubic | straight_line}
//     {kind: polyline, corners_mm: [[x,y,z], ...], closed: true, segment_s, hold_s}
//   cycles: 1                         # default learning cycles per controller
//   initial_state_from: case1         # optional: run directory with learned_<controller>.txt;
//                                     # relative to the parent of the output directory
//   parameters: {...}                 # controller parameters shared by every controller (controller_yaml.hpp)
//   controllers:                      # run in this order; outputs are written in this order
//     sofc: {cycles: 5, long_run_cycles: 10, parameters: {...}}   # all keys optional
// Output: CaseConfig. The reference trajectory is generated separately (reference.hpp).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/robot_layout.hpp"
#include "common/strict_yaml.hpp"
#include "control/controller_params.hpp"
#include "experiment/overrides.hpp"
#include "model/actuator_model.hpp"
#include "plant/plant_options.hpp"

namespace armbench::experiment {

enum class TrajectoryKind { JointSine, PointToPoint, Polyline };

struct TrajectorySpec {
  TrajectoryKind kind = TrajectoryKind::JointSine;
  // joint_sine (Case 1): five via points per joint at t = 0, T/4, T/2, 3T/4, T on
  // q_c + A sin(2 pi t / T), joined by a cubic; q_c = IK(centre_tool_mm).
  std::array<double, 3> centre_tool_mm{};
  std::array<double, 6> amplitude{};  ///< mm (J1), deg (J2..J6)
  double period_s = 4.0;
  // point_to_point (Case 2): straight line, cubic rest-to-rest timing, IK per sample.
  std::array<double, 3> start_mm{}, end_mm{};
  double move_s = 2.5;
  /// false (default, "interpolation: joint_cubic"): rest-to-rest cubic per joint between the IK
  /// solutions of start and end (the straight tool line between the paper's Case 2 points needs
  /// the elbow beyond its +10 deg limit, see src/kinematics/README.md); true ("straight_line"):
  /// straight tool line with the cubic timing, IK at every sample.
  bool cartesian_line = false;
  // polyline (Case 3): straight segments between corners, each with a rest-to-rest cubic.
  std::vector<std::array<double, 3>> corners_mm;
  bool closed = true;
  double segment_s = 2.0;
  double hold_s = 0.0;  ///< rest at the final point after the motion
};

struct ControllerRun {
  std::string name;  ///< flc, sofc, sfrbfnc, pid, hfnc
  control::ControllerConfig config;
  int cycles = 1;           ///< the reported cycle (the paper's count); learned_<name>.txt saved after it
  int long_run_cycles = 0;  ///< if > cycles: keep learning up to this cycle (where does it settle?)
  int total_cycles() const { return std::max(cycles, long_run_cycles); }
};

struct CaseConfig {
  std::filesystem::path file;  ///< the YAML file read
  std::string name;
  std::string description;
  std::filesystem::path urdf, actuators;
  plant::PlantOptions plant;  ///< the `plant:` block (noise_seed is set from `seed` by the runner)
  double control_rate_hz = 200.0;
  std::uint64_t seed = 1;
  TrajectorySpec trajectory;
  std::vector<ControllerRun> controllers;
  std::string initial_state_from;  ///< empty: start from the controllers' initial (empty) state
  int initial_state_line = 0;      ///< line of initial_state_from in the file, for errors
  Overrides
      overrides;  ///< --set edits applied to the case file; those of the actuator file wait for load_case_actuators

  double sample_period() const { return 1.0 / control_rate_hz; }
  const ControllerRun* find(const std::string& controller) const;
};

/// Reads and validates a case file (not the trajectory's reachability: see reference.hpp), with
/// `overrides` (overrides.hpp) applied to the document first; their errors name the override.
CaseConfig load_case(const std::filesystem::path& yaml, const Overrides& overrides = {});

/// The actuator file `cfg.actuators` with the plant.actuators.* overrides of `cfg` applied, validated.
model::ActuatorSet load_case_actuators(const CaseConfig& cfg);
/// Any actuator file with the plant.actuators.* entries of `overrides` applied (the others are ignored), validated.
model::ActuatorSet load_actuators(const std::filesystem::path& yaml, const Overrides& overrides);

/// The learned-state file of `controller` inside a run directory.
std::filesystem::path learned_state_file(const std::filesystem::path& run_dir, const std::string& controller);

/// Where initial_state_from points for an output directory `out`, or nullopt when unset.
std::optional<std::filesystem::path> resolve_initial_state_dir(const CaseConfig& cfg, const std::filesystem::path& out);

}  // namespace armbench::experiment
