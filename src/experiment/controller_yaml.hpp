#pragma once
// Fills the control core's ControllerConfig from a case YAML, strictly.
//
// Input : a YAML mapping with any of the optional blocks (unknown keys are errors):
//           paper_joints, flc {beta_error, beta_error_change, beta_output, universe_limit,
//                error_change_per_second},
//           sofc {gamma, varsigma, forward_gain, reward_delay, consequent_limit},
//           rbfn {hidden, initial_centre, initial_centre_spread, initial_width, initial_weight,
//                 input_scale, input_offset, output_bound, mu_initial, eta, mu_min, mu_max,
//                 max_tries, min_width, forward_gain},
//           pid {kp, ki, kd, derivative_filter_tau, integral_limit},
//           hfnc {hidden, input_scale, initial_weight_scale, seed, output_bound, use_lm,
//                 learning_rate, mu_initial, eta, mu_min, mu_max, max_tries, forward_gain},
//           safety {voltage_min, voltage_max, max_reference_jump, fault_action: hold_last_safe|zero}
//         A per-joint vector may be written as a number (broadcast) or a list.
//         Absent fields keep the paper defaults of control/controller_params.hpp.
// Output: the updated ControllerConfig. Errors: ConfigError (file, line, field, value), including
//         the control core's own validation (control::validate) mapped onto the block's line.
#include "common/strict_yaml.hpp"
#include "control/controller_params.hpp"

namespace armbench::experiment {

/// Applies the fields present in `node` on top of `cfg` (so a case-wide block and a
/// per-controller block can be layered).
void apply_controller_yaml(const YamlNode& node, control::ControllerConfig& cfg);

/// control::validate(cfg), its std::invalid_argument turned into a ConfigError at `where`.
void validate_controller_config(const control::ControllerConfig& cfg, const YamlNode& where);

}  // namespace armbench::experiment
