// The identification spec reader: the file, the fitted parameters, the optimizer (see
// identify_spec.hpp); experiments and targets are in spec_experiments.cpp.
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/config_error.hpp"
#include "common/input_file.hpp"
#include "identify/identify_spec.hpp"
#include "identify/spec_parts.hpp"
#include "model/actuator_model.hpp"

namespace armbench::identify {
namespace spec_detail {
namespace {

std::vector<std::string> read_keys(const YamlNode& p) {
  const YamlNode keys = p.at("keys");
  std::vector<std::string> out;
  if (!keys.is_sequence()) {
    out.push_back(keys.string());
  } else {
    for (const YamlNode& k : keys.items()) out.push_back(k.string());
  }
  if (out.empty()) throw keys.error("names no parameter");
  for (std::size_t i = 0; i < out.size(); ++i) {
    const YamlNode at = keys.is_sequence() ? keys[i] : keys;
    try {
      plant_key_info(out[i]);
    } catch (const params::ParameterError& e) {
      throw at.error(e.problem());
    }
    for (std::size_t j = 0; j < i; ++j)
      if (out[j] == out[i]) throw at.error("named twice");
  }
  return out;
}

void read_discrete(const YamlNode& p, const KeyInfo& info, FitParameter& f) {
  const YamlNode list = p.at("choices");
  if (!list.is_sequence() || list.size() < 2) throw list.error("expected a list of at least two choices");
  for (const YamlNode& c : list.items()) {
    const std::string text = c.scalar_text();
    try {
      f.choices.push_back(params::parse_value(f.keys[0], text, info.type, info.spec->choices));
      params::check_value(f.keys[0], f.choices.back(), info.type, *info.spec);
    } catch (const params::ParameterError& e) {
      throw c.error(e.problem());
    }
    f.choice_names.push_back(text);
  }
}

void read_continuous(const YamlNode& p, const KeyInfo& info, FitParameter& f) {
  if (info.type != params::Type::Real) throw p.at("keys").error("is not a real number: fit it with choices: [...]");
  const YamlNode b = p.at("bounds");
  const std::vector<double> bounds = p.numbers("bounds", 2);
  f.lower = bounds[0];
  f.upper = bounds[1];
  std::string text = "[";
  text.append(params::format_number(f.lower)).append(", ").append(params::format_number(f.upper)).append("]");
  auto bounds_error = [&](const std::string& problem) {
    return ConfigError(b.file(), b.line(), b.path(), text, problem);
  };
  if (!(f.lower < f.upper)) throw bounds_error("bounds reversed or empty: lower must be < upper");
  for (std::size_t i = 0; i < 2; ++i) {
    try {
      params::check_value(f.keys[0], bounds[i], info.type, *info.spec);
    } catch (const params::ParameterError& e) {
      throw b[i].error("outside the schema's physical bounds: " + e.problem());
    }
  }
  const std::string scale = p.string_or("scale", "linear");
  if (scale != "linear" && scale != "log") throw p.at("scale").error("expected linear or log");
  f.log_scale = scale == "log";
  if (f.log_scale && f.lower <= 0.0) throw bounds_error("a log scale needs lower > 0");
  if (f.start[0] < f.lower || f.start[0] > f.upper)
    throw bounds_error("the starting model's value " + params::format_number(f.start[0]) + " lies outside the bounds");
}

FitParameter read_parameter(const YamlNode& p, const PlantValues& start) {
  p.only_keys({"name", "keys", "tie", "bounds", "scale", "choices"});
  FitParameter f;
  f.line = p.line();
  f.keys = read_keys(p);
  f.name = p.string_or("name", f.keys[0]);
  const std::string tie = p.string_or("tie", "equal");
  if (tie != "equal" && tie != "proportional") throw p.at("tie").error("expected equal or proportional");
  f.proportional = tie == "proportional";
  const KeyInfo info = plant_key_info(f.keys[0]);
  for (const std::string& k : f.keys) {
    const KeyInfo other = plant_key_info(k);
    if (!f.proportional && other.spec->key != info.spec->key)
      throw p.at("keys").error("tie: equal needs keys of one parameter (" + info.spec->key + "), " + k + " is not");
    if (f.proportional && other.type != params::Type::Real)
      throw p.at("keys").error("tie: proportional needs real-valued keys, " + k + " is not");
    f.start.push_back(get_plant_value(start, k));
  }
  if (p.has("choices")) {
    if (p.has("bounds") || p.has("scale")) throw p.at("choices").error("a choice has no bounds or scale");
    if (f.proportional) throw p.at("tie").error("choices are tied equal");
    read_discrete(p, info, f);
  } else {
    if (f.proportional && f.start[0] == 0.0) throw p.at("tie").error("proportional tie needs a non-zero first value");
    read_continuous(p, info, f);
  }
  return f;
}

}  // namespace

std::vector<FitParameter> read_parameters_block(const YamlNode& list, const PlantValues& start) {
  if (!list.is_sequence() || list.size() == 0) throw list.error("expected a non-empty list of parameters");
  std::vector<FitParameter> out;
  for (const YamlNode& p : list.items()) {
    out.push_back(read_parameter(p, start));
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      for (const std::string& k : out.back().keys)
        for (const std::string& other : out[i].keys)
          if (k == other) throw p.at("keys").error(k + " is already fitted by '" + out[i].name + "'");
  }
  return out;
}

std::filesystem::path spec_path(const YamlNode& node, const std::filesystem::path& dir) {
  const std::filesystem::path p = node.string();
  return p.is_absolute() ? p : (dir / p).lexically_normal();
}

}  // namespace spec_detail

namespace {

void check_optimizer_methods(const YamlNode& n, const OptimizerSpec& o) {
  if (o.global != "design" && o.global != "crs2" && o.global != "isres")
    throw n.at("global").error("expected design, crs2 or isres");
  if (o.local != "bobyqa" && o.local != "sbplx" && o.local != "neldermead" && o.local != "cobyla")
    throw n.at("local").error("expected bobyqa, sbplx, neldermead or cobyla");
}

void check_optimizer(const YamlNode& n, const OptimizerSpec& o) {
  check_optimizer_methods(n, o);
  if (o.threads < 0) throw n.at("threads").error("must be >= 0 (0: every core)");
  if (o.design < 1) throw n.at("design").error("must be >= 1");
  if (o.starts < 1 || o.starts > o.design) throw n.at("starts").error("must be in [1, design]");
  if (o.local_evaluations < 0) throw n.at("local_evaluations").error("must be >= 0");
  if (!(o.step > 0.0 && o.step <= 0.5)) throw n.at("step").error("must be in (0, 0.5]");
  if (!(o.xtol > 0.0)) throw n.at("xtol").error("must be > 0");
}

OptimizerSpec read_optimizer(const YamlNode& n) {
  OptimizerSpec o;
  n.only_keys({"seed", "threads", "global", "design", "starts", "local", "local_evaluations", "step", "xtol"});
  o.seed = static_cast<std::uint64_t>(n.integer_or("seed", 1));
  o.threads = static_cast<int>(n.integer_or("threads", 0));
  o.global = n.string_or("global", o.global);
  o.design = static_cast<int>(n.integer_or("design", o.design));
  o.starts = static_cast<int>(n.integer_or("starts", o.starts));
  o.local = n.string_or("local", o.local);
  o.local_evaluations = static_cast<int>(n.integer_or("local_evaluations", o.local_evaluations));
  o.step = n.number_or("step", o.step);
  o.xtol = n.number_or("xtol", o.xtol);
  check_optimizer(n, o);
  return o;
}

IdentifiabilitySpec read_identifiability(const YamlNode& n) {
  IdentifiabilitySpec s;
  n.only_keys({"relative_change", "min_increase"});
  s.relative_change = n.number_or("relative_change", s.relative_change);
  s.min_increase = n.number_or("min_increase", s.min_increase);
  if (!(s.relative_change > 0.0 && s.relative_change < 1.0)) throw n.at("relative_change").error("must be in (0, 1)");
  if (!(s.min_increase > 0.0)) throw n.at("min_increase").error("must be > 0");
  return s;
}

}  // namespace

IdentifySpec load_identify_spec(const std::filesystem::path& yaml, const experiment::Overrides& overrides) {
  IdentifySpec spec;
  spec.file = yaml;
  spec.overrides = overrides;
  const YamlNode root = YamlNode::load_file(yaml.string());  // a regular file, size-capped (strict_yaml.hpp)
  spec.text = read_input_file(yaml.string(), kMaxYamlBytes);
  for (const std::string& t : experiment::override_texts(overrides))
    spec.text += "\n--set " + t;  // another --set, another checkpoint
  if (!root.is_map()) throw root.error("expected a mapping (model, parameters, experiments, targets, optimizer)");
  root.only_keys({"model", "parameters", "experiments", "targets", "optimizer", "identifiability"});
  const std::filesystem::path dir = yaml.parent_path();
  spec.experiments = spec_detail::read_experiments_block(root.at("experiments"), dir, overrides);
  spec.actuators_file = spec.experiments.front().config.actuators;
  if (root.has("model")) {
    const YamlNode m = root.at("model");
    m.only_keys({"actuators"});
    spec.actuators_file = spec_detail::spec_path(m.at("actuators"), dir);
  }
  spec.start_actuators = experiment::load_actuators(spec.actuators_file, overrides);
  const PlantValues start{spec.start_actuators, spec.experiments.front().config.plant};
  spec.parameters = spec_detail::read_parameters_block(root.at("parameters"), start);
  spec.targets = spec_detail::read_targets_block(root.at("targets"), spec.experiments, dir);
  if (root.has("optimizer")) spec.optimizer = read_optimizer(root.at("optimizer"));
  if (root.has("identifiability")) spec.identifiability = read_identifiability(root.at("identifiability"));
  return spec;
}

}  // namespace armbench::identify
