// The sweep file reader and the point numbering (see sweep_spec.hpp).
#include "sweep/sweep_spec.hpp"

#include <cmath>
#include <system_error>

#include "common/strict_yaml.hpp"
#include "experiment/manifest.hpp"
#include "sweep/sampling.hpp"

namespace armbench::sweep {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxAxisValues = 100000;

/// A YAML value as the text --set takes ("3", "[1, 2]", "true").
std::string value_text(const YamlNode& n) {
  if (n.raw().IsScalar()) return n.raw().Scalar();
  YAML::Node copy = YAML::Clone(n.raw());
  copy.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

experiment::Overrides read_set(const YamlNode& n) {
  if (!n.is_map()) throw n.error("expected a mapping KEY: VALUE of overrides (README: --set)");
  experiment::Overrides out;
  for (const std::string& k : n.keys()) out.push_back({k, value_text(n.at(k))});
  return out;
}

std::vector<std::string> read_keys(const YamlNode& n) {
  if (n.has("key") == n.has("keys")) throw n.error("give key: or keys: (a list), one of them");
  if (n.has("key")) return {n.string("key")};
  const YamlNode list = n.at("keys");
  if (!list.is_sequence() || list.size() == 0) throw list.error("expected a non-empty list of keys");
  std::vector<std::string> out;
  for (const YamlNode& k : list.items()) out.push_back(k.string());
  return out;
}

std::vector<std::string> range_values(const YamlNode& r) {
  r.only_keys({"from", "to", "count", "scale"});
  const double from = r.number("from"), to = r.number("to");
  const long count = r.integer("count");
  if (count < 1 || count > static_cast<long>(kMaxAxisValues))
    throw r.at("count").error("must be an integer in 1.." + std::to_string(kMaxAxisValues));
  const std::string scale = r.string_or("scale", "linear");
  if (scale != "linear" && scale != "log") throw r.at("scale").error("expected linear or log");
  if (scale == "log" && !(from > 0.0 && to > 0.0)) throw r.error("a log range needs from > 0 and to > 0");
  std::vector<std::string> out;
  for (long i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    const double v = scale == "log" ? from * std::pow(to / from, f) : from + (to - from) * f;
    out.push_back(params::format_number(i + 1 == count && count > 1 ? to : v));  // the end exactly
  }
  return out;
}

Axis read_axis(const YamlNode& n) {
  n.only_keys({"key", "keys", "name", "values", "range"});
  Axis a;
  a.line = n.line();
  a.keys = read_keys(n);
  a.name = n.string_or("name", a.keys.front());
  if (n.has("values") == n.has("range")) throw n.error("give values: or range:, one of them");
  if (n.has("values")) {
    const YamlNode v = n.at("values");
    if (!v.is_sequence() || v.size() == 0) throw v.error("an axis needs at least one value");
    if (v.size() > kMaxAxisValues) throw v.error("more than " + std::to_string(kMaxAxisValues) + " values");
    for (const YamlNode& x : v.items()) a.values.push_back(value_text(x));
  } else {
    a.values = range_values(n.at("range"));
  }
  return a;
}

SampledParameter read_sampled(const YamlNode& n) {
  n.only_keys({"key", "keys", "name", "distribution", "low", "high", "mean", "sd", "median", "sigma", "relative"});
  SampledParameter p;
  p.line = n.line();
  p.keys = read_keys(n);
  p.name = n.string_or("name", p.keys.front());
  for (const std::string& k : p.keys) {
    const experiment::OverrideParameter d = experiment::override_parameter(k);
    if (d.spec == nullptr || d.type == params::Type::Choice || d.type == params::Type::Boolean ||
        !d.spec->allowed.empty())
      throw n.error("'" + k + "' is not a numeric schema parameter: a distribution needs its bounds (use a grid axis)");
  }
  const std::string dist = n.string("distribution");
  auto two = [&](const char* a, const char* b, Distribution d) {
    p.distribution = d;
    p.a = n.number(a);
    p.b = n.number(b);
  };
  if (dist == "uniform") {
    two("low", "high", Distribution::Uniform);
    if (!(p.b > p.a)) throw n.at("high").error("must be greater than low");
  } else if (dist == "normal") {
    two("mean", "sd", Distribution::Normal);
    if (!(p.b > 0.0)) throw n.at("sd").error("must be positive");
  } else if (dist == "lognormal") {
    two("median", "sigma", Distribution::LogNormal);
    if (!(p.a > 0.0)) throw n.at("median").error("must be positive");
    if (!(p.b > 0.0)) throw n.at("sigma").error("must be positive");
  } else {
    throw n.at("distribution").error("expected uniform, normal or lognormal");
  }
  p.relative = n.boolean_or("relative", false);
  return p;
}

void read_samples(const YamlNode& s, SweepSpec& spec) {
  s.only_keys({"count", "seed", "parameters"});
  const long count = s.integer("count");
  if (count < 1 || count > static_cast<long>(kMaxSweepPoints))
    throw s.at("count").error("must be an integer in 1.." + std::to_string(kMaxSweepPoints));
  if (!s.has("seed")) throw s.error("random samples need a seed (samples.seed), or they could not be reproduced");
  const long seed = s.integer("seed");
  if (seed < 0) throw s.at("seed").error("must not be negative");
  const YamlNode ps = s.at("parameters");
  if (!ps.is_sequence() || ps.size() == 0) throw ps.error("expected a non-empty list of sampled parameters");
  for (const YamlNode& p : ps.items()) spec.sampled.push_back(read_sampled(p));
  spec.sample_count = static_cast<std::size_t>(count);
  spec.sample_seed = static_cast<std::uint64_t>(seed);
}

std::vector<std::uint64_t> read_seeds(const YamlNode& n) {
  std::vector<std::uint64_t> out;
  if (n.is_sequence()) {
    if (n.size() == 0) throw n.error("expected at least one seed");
    for (const YamlNode& s : n.items()) {
      const long v = s.integer();
      if (v < 0) throw s.error("must not be negative");
      out.push_back(static_cast<std::uint64_t>(v));
    }
    return out;
  }
  n.only_keys({"first", "count"});
  const long first = n.integer("first"), count = n.integer("count");
  if (first < 0) throw n.at("first").error("must not be negative");
  if (count < 1 || count > static_cast<long>(kMaxAxisValues))
    throw n.at("count").error("must be an integer in 1.." + std::to_string(kMaxAxisValues));
  for (long i = 0; i < count; ++i) out.push_back(static_cast<std::uint64_t>(first + i));
  return out;
}

SweepCase read_case_entry(const YamlNode& n, const fs::path& dir) {
  n.only_keys({"case", "controllers", "set"});
  SweepCase c;
  c.line = n.line();
  c.file = (dir / n.string("case")).lexically_normal();
  if (fs::path(n.string("case")).is_absolute()) c.file = fs::path(n.string("case")).lexically_normal();
  std::error_code ec;  // a path the system refuses (a name over NAME_MAX, no permission) is a ConfigError too
  if (!fs::is_regular_file(c.file, ec))
    throw n.at("case").error("file not found: " + c.file.string() + (ec ? " (" + ec.message() + ")" : ""));
  if (n.has("controllers")) {
    const YamlNode list = n.at("controllers");
    if (!list.is_sequence() || list.size() == 0) throw list.error("expected a non-empty list of controller names");
    for (const YamlNode& x : list.items()) c.controllers.push_back(x.string());
  }
  if (n.has("set")) c.overrides = read_set(n.at("set"));
  return c;
}

void check_name(const YamlNode& n) {
  const std::string s = n.string();
  if (s.empty() || s.size() > 64 ||
      s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") != std::string::npos)
    throw n.error("must be 1..64 characters of A-Z a-z 0-9 _ . -");
}

}  // namespace

SweepSpec load_sweep(const fs::path& file) {
  const YamlNode root = YamlNode::load_file(file.string());
  if (!root.is_map()) throw root.error("a sweep file must be a mapping");
  root.only_keys({"sweep", "description", "cases", "set", "long_runs", "axes", "samples", "seeds"});
  SweepSpec spec;
  spec.file = file;
  spec.sha256 = experiment::sha256_file(file);
  check_name(root.at("sweep"));
  spec.name = root.string("sweep");
  spec.description = root.string_or("description", "");
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const YamlNode cases = root.at("cases");
  if (!cases.is_sequence() || cases.size() == 0) throw cases.error("expected a non-empty list of cases");
  for (const YamlNode& c : cases.items()) spec.cases.push_back(read_case_entry(c, dir));
  if (root.has("set")) spec.overrides = read_set(root.at("set"));
  spec.long_runs = root.boolean_or("long_runs", false);
  if (root.has("axes")) {
    const YamlNode axes = root.at("axes");
    if (!axes.is_sequence() || axes.size() == 0) throw axes.error("expected a non-empty list of axes");
    for (const YamlNode& a : axes.items()) spec.axes.push_back(read_axis(a));
  }
  if (root.has("samples")) read_samples(root.at("samples"), spec);
  if (root.has("seeds")) spec.seeds = read_seeds(root.at("seeds"));
  double n = 1.0;
  for (const Axis& a : spec.axes) n *= static_cast<double>(a.values.size());
  n *= static_cast<double>(std::max<std::size_t>(spec.sample_count, 1)) *
       static_cast<double>(std::max<std::size_t>(spec.seeds.size(), 1));
  if (n > static_cast<double>(kMaxSweepPoints))
    throw root.error("more than " + std::to_string(kMaxSweepPoints) + " points (a work limit)");
  return spec;
}

std::size_t point_count(const SweepSpec& spec) {
  std::size_t n = std::max<std::size_t>(spec.sample_count, 1) * std::max<std::size_t>(spec.seeds.size(), 1);
  for (const Axis& a : spec.axes) n *= a.values.size();
  return n;
}

std::vector<std::string> axis_columns(const SweepSpec& spec) {
  std::vector<std::string> out;
  for (const Axis& a : spec.axes) out.push_back(a.name);
  for (const SampledParameter& p : spec.sampled) out.push_back(p.name);
  if (!spec.seeds.empty()) out.emplace_back("seed");
  return out;
}

SweepPoint make_point(const SweepSpec& spec, std::size_t index) {
  SweepPoint pt;
  pt.index = index;
  const std::size_t nseeds = std::max<std::size_t>(spec.seeds.size(), 1);
  const std::size_t nsamples = std::max<std::size_t>(spec.sample_count, 1);
  std::size_t rest = index / nseeds;
  const std::size_t seed_index = index % nseeds, sample = rest % nsamples;
  rest /= nsamples;
  std::vector<std::size_t> grid(spec.axes.size());
  for (std::size_t i = spec.axes.size(); i-- > 0;) {  // the first axis slowest
    grid[i] = rest % spec.axes[i].values.size();
    rest /= spec.axes[i].values.size();
  }
  for (std::size_t i = 0; i < spec.axes.size(); ++i) {
    const std::string& v = spec.axes[i].values[grid[i]];
    pt.values.push_back(v);
    for (const std::string& k : spec.axes[i].keys) pt.overrides.push_back({k, v});
  }
  for (std::size_t i = 0; i < spec.sampled.size(); ++i) {
    const SampledParameter& p = spec.sampled[i];
    const experiment::OverrideParameter d = experiment::override_parameter(p.keys.front());
    const std::optional<double> v = draw(p, spec.sample_seed, sample, i, *d.spec, d.type);
    if (!v)
      throw ConfigError(spec.file.string(), p.line, p.name, "",
                        "no draw of " + std::to_string(kMaxDraws) + " falls inside the parameter's bounds " +
                            d.spec->physical.describe());
    const std::string text = params::format_number(*v);
    pt.values.push_back(text);
    for (const std::string& k : p.keys) pt.overrides.push_back({k, text});
  }
  if (!spec.seeds.empty()) {
    const std::string s = std::to_string(spec.seeds[seed_index]);
    pt.values.push_back(s);
    pt.overrides.push_back({"seed", s});
  }
  return pt;
}

}  // namespace armbench::sweep
