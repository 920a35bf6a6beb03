// --set KEY=VALUE as edits of the YAML documents a run reads (see overrides.hpp).
#include "experiment/overrides.hpp"

#include <optional>

#include "common/split.hpp"
#include "common/strict_yaml.hpp"
#include "control/controller_schema.hpp"
#include "experiment/cli_support.hpp"
#include "model/actuator_schema.hpp"
#include "plant/plant_options_schema.hpp"

namespace armbench::experiment {
namespace {

constexpr std::string_view kActuatorPrefix = "plant.actuators.";
constexpr std::string_view kControllersPrefix = "controllers.";
constexpr std::string_view kHardwarePrefix = "rt.";

// Where an override goes: mapping keys from the document's root, each optionally followed by a
// list element ("axes[2].max_speed": key axes, element 2, then key max_speed).
struct Segment {
  std::string key;
  std::optional<std::size_t> element;
};
struct Place {
  std::vector<Segment> segments;
  std::string path() const {  // as YamlNode names fields: "a.b.c[2]"
    std::string s;
    for (const Segment& g : segments) {
      s.append(s.empty() ? "" : ".").append(g.key);
      if (g.element)
        s.append("[").append(std::to_string(*g.element)).append("]");  // append: GCC 12 -Wrestrict false positive
    }
    return s;
  }
};

ConfigError override_error(const Override& o, const std::string& problem) {
  return ConfigError("--set", 0, o.key, o.value, problem);
}

std::vector<std::string> split_dots(std::string_view s) {
  std::vector<std::string> out;
  for (std::string_view part : split_at(s, '.')) out.emplace_back(part);
  return out;
}

// "gamma[2]" -> "gamma", 2. A malformed index is the override's error.
std::optional<std::size_t> split_index(const Override& o, std::string& last) {
  const std::size_t open = last.find('[');
  if (open == std::string::npos) return std::nullopt;
  const std::string digits = last.substr(open + 1, last.size() - open - 2);
  if (last.back() != ']' || digits.empty() || digits.size() > 6 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    throw override_error(o, "malformed list index (KEY[i], i = 0, 1, ...)");
  last.resize(open);
  return static_cast<std::size_t>(std::stoul(digits));
}

bool is_controller_key(const std::string& key) { return control::controller_schema().find(key) != nullptr; }

// controllers.<name>.<rest>: the controller's own keys, or its parameters block.
std::vector<std::string> controller_place(const Override& o, std::vector<std::string> keys,
                                          const YAML::Node& case_tree) {
  const std::string& name = keys[1];
  const YAML::Node controllers = case_tree["controllers"];
  if (!controllers.IsMap() || !controllers[name].IsDefined())
    throw override_error(o, "controller '" + name + "' is not in the case file");
  if (keys.size() < 3) return keys;
  const std::string& first = keys[2];
  if (first == "cycles" || first == "long_run_cycles" || first == "parameters") return keys;
  std::string rest;
  for (std::size_t i = 2; i < keys.size(); ++i) rest += (i > 2 ? "." : "") + keys[i];
  std::vector<std::string> out = {"controllers", name, "parameters"};
  if (!is_controller_key(rest) && is_controller_key(name + "." + rest)) out.push_back(name);  // own group
  out.insert(out.end(), keys.begin() + 2, keys.end());
  return out;
}

std::vector<std::string> document_keys(const Override& o, std::vector<std::string> keys, const YAML::Node& case_tree) {
  switch (document_of(o)) {
    case OverrideDocument::Actuators: {
      if (keys.size() < 4) throw override_error(o, "names no actuator parameter (plant.actuators.J<n>.<key>)");
      std::vector<std::string> out = {"actuators"};
      out.insert(out.end(), keys.begin() + 2, keys.end());
      return out;
    }
    case OverrideDocument::Hardware:
      if (keys.size() < 2) throw override_error(o, "names no hardware-configuration key (rt.<key>)");
      return {keys.begin() + 1, keys.end()};
    case OverrideDocument::Case:
      break;
  }
  if (o.key.compare(0, kControllersPrefix.size(), kControllersPrefix) == 0 && keys.size() >= 2)
    return controller_place(o, std::move(keys), case_tree);
  return keys;
}

Place place_of(const Override& o, const YAML::Node& case_tree) {
  std::vector<std::string> keys = split_dots(o.key);
  for (const std::string& k : keys)
    if (k.empty()) throw override_error(o, "empty key segment");
  const std::optional<std::size_t> last = split_index(o, keys.back());
  Place p;
  for (std::string& k : document_keys(o, std::move(keys), case_tree)) {
    const std::optional<std::size_t> element = split_index(o, k);  // a list on the way: axes[2].max_speed
    p.segments.push_back({std::move(k), element});
  }
  p.segments.back().element = last;
  return p;
}

YAML::Node parse_value(const Override& o) {
  try {
    return YamlNode::parse(o.value, "--set " + o.key).raw();
  } catch (const ConfigError& e) {
    throw override_error(o, e.problem());
  }
}

// Element `element` of the list `list` (at `where`): it must be there.
YAML::Node list_element(YAML::Node list, std::size_t element, const std::string& where, const Override& o) {
  if (!list.IsSequence() || list.size() <= element)
    throw override_error(o, "the file holds no list of at least " + std::to_string(element + 1) + " values at '" +
                                where + "'; set the whole list (KEY=[...])");
  YAML::Node item;
  item.reset(list[element]);
  return item;
}

// The mapping that holds the last key of `p`, created on the way where missing (or null); a list
// on the way must be in the file.
YAML::Node parent_mapping(const YAML::Node& root, const Place& p, const Override& o) {
  YAML::Node cur;
  cur.reset(root);
  std::string where;
  for (std::size_t i = 0; i + 1 < p.segments.size(); ++i) {
    const Segment& g = p.segments[i];
    where += (where.empty() ? "" : ".") + g.key;
    YAML::Node next = cur[g.key];
    if (g.element) {
      next.reset(list_element(next, *g.element, where, o));
      where.append("[").append(std::to_string(*g.element)).append("]");
    } else if (!next.IsDefined() || next.IsNull()) {
      cur[g.key] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[g.key]);
    }
    if (!next.IsMap()) throw override_error(o, "'" + where + "' is not a mapping in the file");
    cur.reset(next);
  }
  return cur;
}

void set_place(const YAML::Node& root, const Place& p, const Override& o) {
  if (!root.IsMap()) throw override_error(o, "the document is not a mapping");
  const YAML::Node value = parse_value(o);
  YAML::Node parent = parent_mapping(root, p, o);
  const Segment& last = p.segments.back();
  if (!last.element) {
    parent[last.key] = value;
    return;
  }
  YAML::Node list = parent[last.key];
  list_element(list, *last.element, p.path(), o);  // it must be there
  list[*last.element] = value;
}

bool same_or_inside(const std::string& a, const std::string& b) {  // a is b or a field below b
  return a.compare(0, b.size(), b) == 0 && (a.size() == b.size() || a[b.size()] == '.' || a[b.size()] == '[');
}

// A controller-schema key given without its place: say where it goes.
std::string hint(const Override& o, const ConfigError& e) {
  std::string key = o.key;
  key = key.substr(0, key.find('['));
  if (e.problem().compare(0, 11, "unknown key") != 0 || !is_controller_key(key)) return "";
  return "; a controller parameter is parameters." + o.key + " (every controller) or controllers.<name>." + o.key;
}

}  // namespace

Override parse_override(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == text.size())
    throw UsageError("--set '" + std::string(text.substr(0, 80)) +
                     "': expected KEY=VALUE, e.g. controllers.sofc.gamma=3");
  Override o{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
  if (o.key.find_first_of(" \t\n=") != std::string::npos)
    throw UsageError("--set '" + std::string(text.substr(0, 80)) + "': a key has no spaces");
  return o;
}

Overrides parse_overrides(const std::vector<std::string>& texts) {
  Overrides out;
  for (const std::string& t : texts) out.push_back(parse_override(t));
  return out;
}

std::string override_text(const Override& o) { return o.key + "=" + o.value; }

std::vector<std::string> override_texts(const Overrides& o) {
  std::vector<std::string> out;
  for (const Override& x : o) out.push_back(override_text(x));
  return out;
}

OverrideDocument document_of(const Override& o) {
  if (o.key.compare(0, kActuatorPrefix.size(), kActuatorPrefix) == 0) return OverrideDocument::Actuators;
  if (o.key.compare(0, kHardwarePrefix.size(), kHardwarePrefix) == 0) return OverrideDocument::Hardware;
  return OverrideDocument::Case;
}

namespace {
template <class Config>
OverrideParameter declared(const params::Schema<Config>& schema, const std::string& key) {
  try {
    const auto [p, element] = schema.resolve(key);
    return {&p->spec, p->type};
  } catch (const params::ParameterError&) {
    return {};
  }
}
}  // namespace

OverrideParameter override_parameter(const std::string& key) {
  const std::vector<std::string> keys = split_dots(key);
  auto rest = [&](std::size_t from) {
    std::string s;
    for (std::size_t i = from; i < keys.size(); ++i) s += (i > from ? "." : "") + keys[i];
    return s;
  };
  if (document_of({key, ""}) == OverrideDocument::Actuators) return declared(model::actuator_schema(), rest(2));
  if (keys.size() >= 2 && keys[0] == "plant") return declared(plant::plant_options_schema(), rest(1));
  if (keys.size() >= 2 && keys[0] == "parameters") return declared(control::controller_schema(), rest(1));
  if (keys.size() >= 3 && keys[0] == "controllers") {
    const std::size_t from = keys[2] == "parameters" ? 3 : 2;
    const OverrideParameter p = declared(control::controller_schema(), rest(from));
    return p.spec || from == 3 ? p : declared(control::controller_schema(), keys[1] + "." + rest(2));
  }
  return {};
}

void apply_overrides(const YAML::Node& tree, const Overrides& overrides, OverrideDocument document,
                     const YAML::Node& case_tree) {
  for (const Override& o : overrides)
    if (document_of(o) == document) set_place(tree, place_of(o, case_tree), o);
}

void refuse_document(const Overrides& overrides, OverrideDocument document, const std::string& problem) {
  for (const Override& o : overrides)
    if (document_of(o) == document) throw override_error(o, problem);
}

ConfigError attribute_to_override(const ConfigError& e, const Overrides& overrides, OverrideDocument document,
                                  const YAML::Node& case_tree) {
  std::string all;
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {  // the last one set wins
    if (document_of(*it) != document) continue;
    all.insert(0, all.empty() ? override_text(*it) : override_text(*it) + ", ");
    const std::string place = place_of(*it, case_tree).path();
    if (same_or_inside(e.field(), place) || same_or_inside(place, e.field()))
      return ConfigError("--set", 0, it->key, it->value, e.problem() + hint(*it, e));
  }
  if (all.empty()) return e;
  return ConfigError(e.file(), e.line(), e.field(), e.value(), e.problem() + " (with --set " + all + ")");
}

}  // namespace armbench::experiment
