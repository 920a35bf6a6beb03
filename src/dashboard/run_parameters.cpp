// The form's parameters and their overrides (see run_parameters.hpp).
#include "dashboard/run_parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <regex>
#include <span>

#include "control/controller_kinds.hpp"
#include "control/controller_schema.hpp"
#include "dashboard/run_request.hpp"

namespace armbench::dashboard {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxParameters = 200;
constexpr std::string_view kControllersPrefix = "controllers.";

// The paper's parameters the page shows per joint (section 4, Table 2) and the PID gains.
const std::vector<std::string> kFormKeys = {"sofc.gamma",
                                            "sofc.varsigma",
                                            "flc.beta_error",
                                            "flc.beta_error_change",
                                            "flc.beta_output",
                                            "rbfn.mu_initial",
                                            "rbfn.eta",
                                            "rbfn.initial_centre",
                                            "rbfn.initial_width",
                                            "rbfn.initial_weight",
                                            "pid.kp",
                                            "pid.ki",
                                            "pid.kd"};

bool starts_with(const std::string& s, std::string_view prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// Whether a controller of this kind reads the parameter (control/controller_kinds.hpp).
bool used_by(const control::ControllerConfig& c, const std::string& key) {
  const control::Preset& p = control::preset_of(c.kind);
  if (starts_with(key, "flc.")) return p.has_fuzzy_joints();
  if (starts_with(key, "sofc.")) return p.learns_rule_tables();
  if (starts_with(key, "rbfn.")) return p.compensator == control::CompensatorKind::Rbfn;
  return true;  // pid.*: J6 of every kind, every joint of pid
}

json described(const control::ControllerConfig& c, bool only_used) {
  const auto& schema = control::controller_schema();
  json list = json::array();
  for (const std::string& key : kFormKeys) {
    const auto* p = schema.find(key);
    if (!p || (only_used && !used_by(c, key))) continue;
    list.push_back({{"key", key},
                    {"unit", std::string(p->spec.unit)},
                    {"bounds", p->spec.physical.describe()},
                    {"meaning", std::string(p->spec.meaning)},
                    {"source", std::string(p->spec.source)},
                    {"list", p->shape == params::Shape::List},
                    {"value", p->get(c)}});
  }
  return list;
}

// One value through the schema, on a scratch configuration (the bound in the message), as the
// YAML text of its override; numbers in their shortest round-trip form (0.35, not 0.34999...).
std::string checked_value(const std::string& key, const json& value) {
  const auto& schema = control::controller_schema();
  control::ControllerConfig scratch;
  if (value.is_number()) {
    schema.set(scratch, key, value.get<double>());
    return params::format_number(value.get<double>());
  }
  if (value.is_boolean()) {
    schema.set(scratch, key, value.get<bool>() ? 1.0 : 0.0);
    return value.get<bool>() ? "true" : "false";
  }
  if (value.is_string()) {
    schema.set_text(scratch, key, value.get<std::string>());
    YAML::Emitter text;  // quoted as YAML needs it
    text << value.get<std::string>();
    return text.c_str();
  }
  if (value.is_array() && !value.empty() && value.size() <= 64 &&
      std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_number(); })) {
    const std::vector<double> list = value.get<std::vector<double>>();
    schema.set(scratch, key, std::span<const double>(list));
    std::string text;
    for (double v : list) text.append(text.empty() ? "[" : ", ").append(params::format_number(v));
    return text + "]";
  }
  throw params::ParameterError(key, value.dump(), "expected a number, true/false, a name or a list of numbers");
}

// The request key's schema key: "sofc.gamma", or the part after controllers.<name>.
std::string schema_key(const std::string& key) {
  if (!starts_with(key, kControllersPrefix)) return key;
  static const std::regex own("controllers\\.[A-Za-z0-9_-]{1,64}\\.(.+)");
  std::smatch m;
  if (!std::regex_match(key, m, own)) throw RequestError(key, key + ": expected controllers.<name>.<parameter>");
  return m[1];
}

}  // namespace

json form_parameters(const experiment::CaseConfig& cfg) {
  json own = json::object();
  for (const auto& r : cfg.controllers) own[r.name] = described(r.config, true);
  return {{"case_wide", described(cfg.controllers.front().config, false)}, {"controllers", own}};
}

experiment::Overrides parameter_overrides(const json& parameters) {
  if (!parameters.is_object()) throw RequestError("parameters", "parameters must be an object of schema keys");
  if (parameters.size() > kMaxParameters) throw RequestError("parameters", "too many parameters");
  experiment::Overrides overrides;
  for (const auto& [key, value] : parameters.items()) {
    if (key.find('[') != std::string::npos) throw RequestError(key, key + ": give the whole list, not one element");
    const std::string own = schema_key(key);
    const std::string controller = key.substr(0, key.size() - own.size());  // "controllers.<name>." or ""
    std::string text;
    try {
      text = checked_value(own, value);
    } catch (const params::ParameterError& e) {
      throw RequestError(key, controller + e.what());
    }
    overrides.push_back({controller.empty() ? "parameters." + key : key, text});
  }
  return overrides;
}

}  // namespace armbench::dashboard
