#pragma once
// A sweep file (experiments/sweeps/*.yaml) read strictly, and its points.
//
// Input : the YAML path. Relative paths inside it are relative to its directory. Schema (every key
//         checked; unknown keys, empty axes, bad ranges, a distribution without a seed are
//         ConfigErrors naming file, line and field):
//   sweep: robustness                    # name, 1..64 characters [A-Za-z0-9_.-]
//   description: "..."                   # optional
//   cases:                               # run in this order within every point
//     - case: ../case1.yaml              # a case file
//       controllers: [sofc, sfrbfnc]     # optional subset (default: every controller of the case)
//       set: {KEY: VALUE, ...}           # optional --set overrides of this case only
//     - case: ../case2.yaml              # initial_state_from: case1 -> the learned state the same
//                                        # point's case1 saved (a case that starts from a learned
//                                        # state must follow the case it names)
//   set: {KEY: VALUE, ...}               # optional overrides of every case (experiment/overrides.hpp)
//   long_runs: false                     # optional: also run long_run_cycles (default: the reported cycles)
//   axes:                                # optional grid: every combination, the first axis slowest
//     - key: parameters.sofc.gamma       # or keys: [K1, K2] (one value set on each); name: column
//       values: [0.1, 0.7, 3]            # YAML scalars or lists, or
//       range: {from: 0.05, to: 5, count: 8, scale: log}   # scale: linear (default) or log
//   samples:                             # optional random samples (per grid point)
//     count: 200
//     seed: 7                            # required
//     parameters:
//       - key: plant.actuators.J3.motor.kt     # or keys: [...] (one draw set on each)
//         distribution: uniform          # {low, high} | normal {mean, sd} | lognormal {median, sigma}
//         low: 0.9
//         high: 1.1
//         relative: true                 # optional: the draw multiplies the first case's value
//   seeds: [1, 2, 3]                     # optional: the plant's noise seed (case key `seed`), or
//                                        # {first: 1, count: 3}
// Every draw is truncated to the parameter's schema bounds (physical and work: redrawn until
// inside). A key a distribution draws must be a schema parameter (its bounds must be known).
// Output: SweepSpec; points: grid x samples x seeds, numbered 0.. in that nesting (grid slowest).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/overrides.hpp"

namespace armbench::sweep {

struct SweepCase {
  std::filesystem::path file;            ///< the case file (normalised)
  std::vector<std::string> controllers;  ///< empty: every controller of the case
  experiment::Overrides overrides;       ///< its `set:`
  int line = 0;
};

/// A grid axis: the same value set on each of its keys, one column.
struct Axis {
  std::string name;  ///< the column (default: the first key)
  std::vector<std::string> keys;
  std::vector<std::string> values;  ///< YAML text, as --set takes it
  int line = 0;
};

enum class Distribution { Uniform, Normal, LogNormal };

struct SampledParameter {
  std::string name;  ///< the column (default: the first key)
  std::vector<std::string> keys;
  Distribution distribution = Distribution::Uniform;
  double a = 0.0, b = 1.0;  ///< uniform: low, high; normal: mean, sd; lognormal: median, sigma
  bool relative = false;
  double nominal = 1.0;  ///< relative: the first case's value of keys[0] (set by prepare_sweep)
  int line = 0;
};

struct SweepSpec {
  std::filesystem::path file;
  std::string sha256;  ///< of the sweep file: shards and resumed runs must agree
  std::string name, description;
  std::vector<SweepCase> cases;
  experiment::Overrides overrides;  ///< `set:` of every case
  bool long_runs = false;
  std::vector<Axis> axes;
  std::size_t sample_count = 0;
  std::uint64_t sample_seed = 0;
  std::vector<SampledParameter> sampled;
  std::vector<std::uint64_t> seeds;  ///< empty: the cases' own seed
};

/// Work limit: the most points a sweep file may define.
inline constexpr std::size_t kMaxSweepPoints = 1'000'000;

SweepSpec load_sweep(const std::filesystem::path& file);

std::size_t point_count(const SweepSpec& spec);
/// The axis columns of the table: grid axes, sampled parameters, then "seed" (when seeds are swept).
std::vector<std::string> axis_columns(const SweepSpec& spec);

struct SweepPoint {
  std::size_t index = 0;
  std::vector<std::string> values;  ///< one per axis column
  experiment::Overrides overrides;  ///< what the point sets (after the files' and sweep's own)
};

/// Point `index` (< point_count). Deterministic: a sample depends on the seed and its index only.
SweepPoint make_point(const SweepSpec& spec, std::size_t index);

}  // namespace armbench::sweep
