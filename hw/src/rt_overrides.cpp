// armbench-rt's --set (see rt_overrides.hpp).
#include "rt_overrides.hpp"

#include "common/config_error.hpp"

namespace armbench::hw {

experiment::Overrides parse_rt_overrides(const std::vector<std::string>& texts) {
  experiment::Overrides all = experiment::parse_overrides(texts);
  for (const experiment::Override& o : all)
    if (o.key.compare(0, 6, "plant.") == 0)
      throw ConfigError("--set", 0, o.key, o.value,
                        "a parameter of the simulated plant; armbench-rt drives the robot on the card "
                        "(the virtual card's plant is configured in its own file, ARMBENCH_VPCI8136_CONFIG)");
  return all;
}

experiment::Overrides case_overrides(const experiment::Overrides& all) {
  experiment::Overrides out;
  for (const experiment::Override& o : all)
    if (experiment::document_of(o) != experiment::OverrideDocument::Hardware) out.push_back(o);
  return out;
}

HwConfig load_hw_config(const std::string& path, const experiment::Overrides& all) {
  const YamlNode root = YamlNode::load_file(path);
  const YAML::Node tree = root.raw();  // shares root's nodes: the edits are what the reader sees
  experiment::apply_overrides(tree, all, experiment::OverrideDocument::Hardware, YAML::Node());
  try {
    return read_hw_config(root, path);
  } catch (const ConfigError& e) {
    throw experiment::attribute_to_override(e, all, experiment::OverrideDocument::Hardware, YAML::Node());
  }
}

}  // namespace armbench::hw
