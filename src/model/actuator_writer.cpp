// The actuator YAML writer (see actuator_writer.hpp): the schema's keys nested by their dotted
// groups, the innermost group of each joint as one flow mapping per line.
#include "model/actuator_writer.hpp"

#include <map>

#include "model/actuator_schema.hpp"

namespace armbench::model {
namespace {

// One level of the key tree of a joint: leaves (in schema order) and sub-groups (in first-seen order).
// The name lives in the group itself: a std::pair<std::string, Group> member would need Group
// complete where it is declared (clang with libstdc++ refuses it; std::vector<Group> is fine).
struct Group {
  std::string name;
  std::vector<std::pair<std::string, std::string>> leaves;
  std::vector<Group> groups;
  Group& child(const std::string& child_name) {
    for (auto& g : groups)
      if (g.name == child_name) return g;
    groups.push_back(Group{child_name, {}, {}});
    return groups.back();
  }
};

void insert(Group& root, const std::string& key, const std::string& value) {
  Group* g = &root;
  std::size_t begin = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', begin)) {
    g = &g->child(key.substr(begin, dot - begin));
    begin = dot + 1;
  }
  g->leaves.emplace_back(key.substr(begin), value);
}

void emit(const Group& g, const std::string& indent, std::string& out) {
  for (const Group& sub : g.groups) {
    const std::string& name = sub.name;
    if (sub.groups.empty()) {
      out += indent + name + ": {";
      for (std::size_t i = 0; i < sub.leaves.size(); ++i)
        out += (i ? ", " : "") + sub.leaves[i].first + ": " + sub.leaves[i].second;
      out += "}\n";
    } else {
      out += indent + name + ":\n";
      emit(sub, indent + "  ", out);
    }
  }
  for (const auto& [name, value] : g.leaves) out.append(indent).append(name).append(": ").append(value).append("\n");
}

}  // namespace

std::string actuator_yaml(const ActuatorSet& set, const std::vector<std::string>& header_comments) {
  const params::Schema<ActuatorSet>& schema = actuator_schema();
  std::string out;
  for (const std::string& line : header_comments) out += "# " + line + "\n";
  out += "actuators:\n";
  for (std::size_t j = 0; j < schema.joint_labels().size(); ++j) {
    Group joint;
    for (const auto& p : schema.parameters()) {
      if (!p.applies(j)) continue;
      const double v = p.get(set)[j];
      insert(joint, p.spec.key, params::format_value(v, p.type, p.spec.choices));
    }
    out += "  " + std::string(schema.joint_labels()[j]) + ":\n";
    emit(joint, "    ", out);
  }
  return out;
}

}  // namespace armbench::model
