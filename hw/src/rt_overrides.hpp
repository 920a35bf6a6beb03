#pragma once
// `armbench-rt --set KEY=VALUE`: the overrides of armbench (experiment/overrides.hpp) for the
// hardware target: rt.<key> edits the hardware configuration (rt.yaml: rt.start_tolerance,
// rt.axes[2].max_tracking_error), every other key the case file (seed, trajectory.period_s,
// controllers.pid.pid.kp, parameters.sofc.gamma).
//
// Inputs : the --set texts as given; the rt.yaml path.
// Outputs: the parsed overrides (in order, for the run and its manifest); the hardware
//          configuration with the rt.* ones applied and checked exactly like the file.
// Errors : UsageError for a malformed KEY=VALUE; ConfigError naming the override ("--set", key,
//          value, problem) for a plant key (plant.*: the simulator's plant, which a real robot does
//          not have) and for a value the configuration reader refuses. Nothing is opened or written.
// Uses only armbench_case's override library (no plant, no Bullet: the hw preset builds it).
#include <string>
#include <vector>

#include "experiment/overrides.hpp"
#include "hw_config.hpp"

namespace armbench::hw {

experiment::Overrides parse_rt_overrides(const std::vector<std::string>& texts);

/// The overrides of the case file (every one but rt.*), for experiment::load_case.
experiment::Overrides case_overrides(const experiment::Overrides& all);

/// load_hw_config with the rt.* overrides of `all` applied to the document first.
HwConfig load_hw_config(const std::string& path, const experiment::Overrides& all);

}  // namespace armbench::hw
