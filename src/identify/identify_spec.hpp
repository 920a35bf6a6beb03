#pragma once
// An identification spec (`armbench identify SPEC.yaml`) read strictly into plain values.
//
// Input : the YAML path; relative paths inside it are relative to the spec's directory. Layout
//         (every key checked; README.md in this folder has a full example):
//   model: {actuators: PATH}              # optional: the starting model (default: the first
//                                         # experiment's case model); the URDF is each case's
//   parameters:                           # what is fitted, at least one
//     - name: J3 rotor inertia            # optional (default: the first key)
//       keys: [plant.actuators.J3.motor.rotor_inertia]   # one key, or several tied together
//       tie: equal | proportional         # proportional: the others keep their ratio to the first
//       bounds: [1.0e-5, 3.0e-5]          # inside the schema's physical bounds, lower < upper
//       scale: linear | log               # log needs lower > 0
//     - keys: [plant.actuators.J3.amplifier.mode]
//       choices: [voltage, velocity]      # a discrete choice: every combination is fitted
//   experiments:                          # run as `armbench run` runs them, in this order
//     - name: c1                          # unique
//       case: ../case1.yaml
//       controller: pid                   # a controller of the case file
//       cycles: 1                         # optional (default: the case's reported cycle)
//       initial_state_from: <experiment>  # optional: an earlier experiment's learned state
//       seed: 1                           # optional override of the case's seed
//       plant: {...}                      # optional plant-option overrides (plant_options_schema)
//       parameters: {...}                 # optional controller-parameter overrides (controller_yaml)
//   targets:                              # at least one; objective = sum of squared residuals
//     - {kind: timeseries, experiment: c1, cycle: 1, file: run/timeseries_pid_c1.csv,
//        channels: {J3_meas: 1.0, J2_err: 4.0}}      # residual sqrt(w / K) (ours(k) - recorded(k))
//     - {kind: metric, experiment: c1, cycle: 5, channel: J3, metric: rms_error,
//        value: 0.0215, weight: 1.0}                  # residual sqrt(w) ln(ours / value)
//   optimizer: {seed: 1, threads: 0, global: design, design: 24, starts: 2, local: bobyqa,
//               local_evaluations: 80, step: 0.1, xtol: 1e-4}
//   identifiability: {relative_change: 0.05, min_increase: 1.0e-6}
// Output: IdentifySpec (the parsed experiments carry their case file; the recorded series are read).
// Errors: ConfigError naming file, line, field and value, before anything runs: an unknown key or
//         parameter, reversed bounds or bounds outside the schema's physical bounds, an empty
//         parameter or target list, a target naming an unknown experiment, a cycle the experiment
//         does not run, or a channel it does not produce.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/case_config.hpp"
#include "experiment/reference.hpp"
#include "identify/recorded_series.hpp"
#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"

namespace armbench::identify {

/// One fitted quantity: a continuous value in [lower, upper] or one of several choices.
struct FitParameter {
  std::string name;
  std::vector<std::string> keys;  ///< "plant.actuators.J3.motor.kt", "plant.encoder_noise_counts"
  bool proportional = false;      ///< tie: the keys after the first keep their start ratio to it
  bool log_scale = false;
  double lower = 0.0, upper = 1.0;
  std::vector<double> choices;            ///< discrete: the stored values (a choice's index)
  std::vector<std::string> choice_names;  ///< discrete: as written in the spec
  std::vector<double> start;              ///< the starting model's value of every key
  int line = 0;
  bool discrete() const { return !choices.empty(); }
};

struct Experiment {
  std::string name;
  experiment::CaseConfig config;  ///< with the overrides applied
  experiment::ControllerRun run;  ///< the controller, with run.cycles the cycles run
  model::RobotModel robot;        ///< the case's URDF
  experiment::ReferenceTable reference;
  int chain_from = -1;  ///< index of the experiment whose learned state starts this one
  std::optional<std::filesystem::path> initial_state_file;  ///< from the case's initial_state_from
  int line = 0;
};

enum class TargetKind { TimeSeries, Metric };

struct Target {
  TargetKind kind = TargetKind::Metric;
  std::size_t experiment = 0;
  int cycle = 1;
  // time series
  std::filesystem::path file;
  std::vector<std::pair<Channel, double>> channels;  ///< channel and weight
  RecordedSeries recorded;
  // metric
  Channel metric_channel;  ///< J<n> or X/Y/Z, kind Error
  bool rms = true;         ///< rms_error, else max_abs_error
  double value = 0.0, weight = 1.0;
  int line = 0;
};

struct OptimizerSpec {
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: every core (std::thread::hardware_concurrency)
  /// The global phase: "design" (Latin hypercube, one parallel batch) or an NLopt global method,
  /// "crs2" (controlled random search with local mutation) or "isres" (evolution strategy), each
  /// sequential within a combination (the combinations run in parallel).
  std::string global = "design";
  int design = 24;               ///< global-phase evaluations per combination of choices
  int starts = 2;                ///< best design points refined locally, per combination
  std::string local = "bobyqa";  ///< NLopt: bobyqa, sbplx, neldermead, cobyla
  int local_evaluations = 80;    ///< per start
  double step = 0.1;             ///< initial local step, normalized units (bounds = [0, 1])
  double xtol = 1e-4;            ///< normalized
};

struct IdentifiabilitySpec {
  double relative_change = 0.05;  ///< the change of a parameter the table is about
  double min_increase = 1e-6;     ///< objective increase that counts as "determined"
};

struct IdentifySpec {
  std::filesystem::path file;
  std::string text;                 ///< the spec file's bytes and the overrides' texts (the checkpoint is tied to them)
  experiment::Overrides overrides;  ///< --set: applied to every experiment's case and to the starting model
  std::filesystem::path actuators_file;
  model::ActuatorSet start_actuators;
  std::vector<FitParameter> parameters;
  std::vector<Experiment> experiments;
  std::vector<Target> targets;
  OptimizerSpec optimizer;
  IdentifiabilitySpec identifiability;
};

/// `overrides` (--set, experiment/overrides.hpp) edit every experiment's case file (before its own
/// seed / plant / parameters keys) and the starting model's actuator file; errors name the override.
IdentifySpec load_identify_spec(const std::filesystem::path& yaml, const experiment::Overrides& overrides = {});

}  // namespace armbench::identify
