// Strict reader of the actuator YAML (see actuator_model.hpp): the keys, bounds and constraints
// are those of the actuator schema (actuator_schema.hpp).
#include "model/actuator_model.hpp"

#include "common/schema_yaml.hpp"
#include "common/strict_yaml.hpp"
#include "model/actuator_schema.hpp"

namespace armbench::model {
namespace {

ActuatorSet read_set(const YamlNode& root) {
  if (!root.is_map()) throw root.error("expected a mapping with key 'actuators'");
  root.only_keys({"actuators"});
  const YamlNode acts = root.at("actuators");
  if (!acts.is_map()) throw acts.error("expected a mapping J1..J6");
  ActuatorSet set;
  for (std::size_t i = 0; i < kNumJoints; ++i) set[i].kind = kJointKinds[i];
  read_parameters(acts, actuator_schema(), set);
  check_parameters(acts, actuator_schema(), set);
  return set;
}

}  // namespace

ActuatorSet load_actuators(const std::string& path) { return read_set(YamlNode::load_file(path)); }

ActuatorSet read_actuators(const YamlNode& root) { return read_set(root); }

ActuatorSet parse_actuators(const std::string& text, const std::string& name) {
  return read_set(YamlNode::parse(text, name));
}

}  // namespace armbench::model
