// Plant parameters by their YAML path (see plant_keys.hpp).
#include "identify/plant_keys.hpp"

#include "model/actuator_schema.hpp"
#include "plant/plant_options_schema.hpp"

namespace armbench::identify {
namespace {

constexpr std::string_view kActuatorPrefix = "plant.actuators.";
constexpr std::string_view kPlantPrefix = "plant.";

bool starts_with(const std::string& s, std::string_view p) { return s.compare(0, p.size(), p) == 0; }

}  // namespace

KeyInfo plant_key_info(const std::string& key) {
  if (starts_with(key, kActuatorPrefix)) {
    const auto [p, element] = model::actuator_schema().resolve(key.substr(kActuatorPrefix.size()));
    if (!element) throw params::ParameterError(key, "", "names no joint (plant.actuators.J<n>.<key>)");
    return {&p->spec, p->type, true};
  }
  if (starts_with(key, kPlantPrefix)) {
    const auto [p, element] = plant::plant_options_schema().resolve(key.substr(kPlantPrefix.size()));
    if (!p->spec.set_by.empty())
      throw params::ParameterError(key, "", "is set by " + std::string(p->spec.set_by) + ", not fitted");
    return {&p->spec, p->type, false};
  }
  throw params::ParameterError(key, "", "unknown plant parameter (plant.actuators.J<n>.<key> or plant.<option>)");
}

double get_plant_value(const PlantValues& v, const std::string& key) {
  if (starts_with(key, kActuatorPrefix))
    return model::actuator_schema().get(v.actuators, key.substr(kActuatorPrefix.size()));
  return plant::plant_options_schema().get(v.options, key.substr(kPlantPrefix.size()));
}

void set_plant_value(PlantValues& v, const std::string& key, double value) {
  if (starts_with(key, kActuatorPrefix))
    model::actuator_schema().set(v.actuators, key.substr(kActuatorPrefix.size()), value);
  else
    plant::plant_options_schema().set(v.options, key.substr(kPlantPrefix.size()), value);
}

void check_plant_values(const PlantValues& v) {
  model::actuator_schema().check(v.actuators);
  plant::plant_options_schema().check(v.options);
}

}  // namespace armbench::identify
