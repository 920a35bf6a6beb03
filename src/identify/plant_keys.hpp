#pragma once
// The keys a spec fits: every plant parameter of the schemas, by its YAML path.
//   plant.actuators.J<n>.<key of model/actuator_schema.hpp>   e.g. plant.actuators.J3.motor.kt
//   plant.<key of plant/plant_options_schema.hpp>             e.g. plant.encoder_noise_counts
//
// Inputs : a key; the values to read or change (PlantValues: one experiment's plant).
// Outputs: the key's declaration (bounds, type, choices), get/set through the schema (every
//          value bounds-checked), and the schema's cross-field rules (check_plant_values).
//          Errors: params::ParameterError naming the key.
#include <string>

#include "common/parameter_spec.hpp"
#include "model/actuator_model.hpp"
#include "plant/plant_options.hpp"

namespace armbench::identify {

struct PlantValues {
  model::ActuatorSet actuators;
  plant::PlantOptions options;
};

struct KeyInfo {
  const params::Spec* spec = nullptr;
  params::Type type = params::Type::Real;
  bool actuator = true;  ///< false: a plant option
};

/// The declaration behind a key; ParameterError for an unknown key or one set by something else.
KeyInfo plant_key_info(const std::string& key);
double get_plant_value(const PlantValues& v, const std::string& key);
void set_plant_value(PlantValues& v, const std::string& key, double value);
/// The schemas' bounds and cross-field rules (e.g. breakaway >= coulomb); ParameterError.
void check_plant_values(const PlantValues& v);

}  // namespace armbench::identify
