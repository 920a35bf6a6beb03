#pragma once
// Builds a controller from a ControllerConfig.
//
// Input : ControllerConfig (controller_params.hpp), filled by the experiment layer from YAML.
// Output: the controller, all memory allocated; or std::invalid_argument naming the offending
//         field and value when the configuration is inconsistent (wrong vector size, a non-finite
//         or non-positive value where a positive one is needed, paper_joints > num_joints, ...).
#include <memory>

#include "control/controller.hpp"
#include "control/controller_params.hpp"

namespace armbench::control {

/// Throws std::invalid_argument("<field>: <reason> (value ...)") when cfg is unusable.
void validate(const ControllerConfig& cfg);

std::unique_ptr<Controller> make_controller(const ControllerConfig& cfg);

}  // namespace armbench::control
