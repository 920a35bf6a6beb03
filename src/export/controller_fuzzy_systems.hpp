#pragma once
// The fuzzy inference systems of a controller, one per fuzzy joint (J1..J<paper_joints>), for the
// exporters (fuzzy_system_files.hpp).
//
// Inputs : the controller's configuration (from its case file) and the text of its learned state
//          (learned_<controller>.txt, control/core/learned_state_file.hpp); for a kind whose tables
//          are fixed (FLC, HFNC) the text may be empty and the state-evaluation table is used.
// Output : one FuzzyJointSystem per fuzzy joint, named "<controller>_J<i>", with the joint's scaling
//          factors; empty for a kind without a fuzzy law (PID).
// Errors : std::runtime_error naming the section when a learned table is missing or malformed.
#include <string>
#include <vector>

#include "control/controller_params.hpp"
#include "export/fuzzy_system_files.hpp"

namespace armbench::exporting {

std::vector<FuzzyJointSystem> controller_fuzzy_systems(const control::ControllerConfig& cfg, const std::string& name,
                                                       const std::string& learned_state_text);

}  // namespace armbench::exporting
