#pragma once
// The resolved configuration of a run for its manifest.json: every parameter after the schema's
// defaults, the case file's values and the command-line overrides (cycles, seed, controller
// selection), so a reader can rerun or compare runs without re-deriving what the files meant.
//
// Inputs : the CaseConfig as the runner uses it (overrides applied), the controllers selected,
//          the actuator set read from the case's actuator YAML.
// Output : JSON {"case": {...rates, seed, cycles, trajectory...},
//                "controllers": {name: {key: value}},      (control/controller_schema)
//                "plant": {key: value},                    (plant/plant_options_schema)
//                "actuators": {key: value}}                (model/actuator_schema, "J<n>.<key>" lists)
//          Values: numbers in the schema's unit (docs/parameters.md), lists as arrays, choices as
//          their names, booleans as true/false.
#include <nlohmann/json.hpp>

#include <vector>

#include "experiment/case_config.hpp"
#include "model/actuator_model.hpp"

namespace armbench::experiment {

nlohmann::json resolved_configuration(const CaseConfig& cfg, const std::vector<ControllerRun>& selected,
                                      const model::ActuatorSet& actuators);

}  // namespace armbench::experiment
