#pragma once
// Writes an ActuatorSet as a complete actuator YAML (the layout of models/rvm1_slide.actuators.yaml),
// every key of the actuator schema for every joint it applies to, so the file loads with
// load_actuators() and is read by every command that takes a model.
//
// Inputs : the ActuatorSet, header comment lines (without "# ").
// Output : the YAML text: numbers in their shortest round-trip form, choices by name; reading it
//          back gives the same ActuatorSet bit for bit.
#include <string>
#include <vector>

#include "model/actuator_model.hpp"

namespace armbench::model {

std::string actuator_yaml(const ActuatorSet& set, const std::vector<std::string>& header_comments);

}  // namespace armbench::model
