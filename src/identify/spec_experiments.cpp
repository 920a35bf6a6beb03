// The identification spec reader: experiments and targets (see identify_spec.hpp).
#include <cmath>

#include "experiment/case_config.hpp"
#include "experiment/controller_yaml.hpp"
#include "identify/identify_spec.hpp"
#include "identify/spec_parts.hpp"
#include "plant/plant_options_schema.hpp"

namespace armbench::identify {
namespace spec_detail {
namespace {

// Plant-option overrides, key by key (every option optional here).
void apply_plant_overrides(const YamlNode& n, plant::PlantOptions& options) {
  if (!n.is_map()) throw n.error("expected a mapping of plant options");
  for (const std::string& key : n.keys()) {
    const YamlNode v = n.at(key);
    try {
      const auto [p, element] = plant::plant_options_schema().resolve(key);
      if (!p->spec.set_by.empty()) throw v.error("is set by " + std::string(p->spec.set_by));
      plant::plant_options_schema().set_text(options, key, v.scalar_text());
    } catch (const params::ParameterError& e) {
      throw v.error(e.problem());
    }
  }
}

int find_experiment(const std::vector<Experiment>& list, const YamlNode& name_node) {
  const std::string name = name_node.string();
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  throw name_node.error("no experiment of this name before this point");
}

// Where the controller's learned state comes from: an earlier experiment, a file, or nothing.
void read_initial_state(const YamlNode& e, const std::vector<Experiment>& earlier, const std::filesystem::path& dir,
                        Experiment& x) {
  if (e.has("initial_state_from") && e.has("initial_state_file"))
    throw e.at("initial_state_file").error("give initial_state_from or initial_state_file, not both");
  if (e.has("initial_state_from")) {
    x.chain_from = find_experiment(earlier, e.at("initial_state_from"));
    if (earlier[x.chain_from].run.name != x.run.name)
      throw e.at("initial_state_from")
          .error("that experiment runs another controller (" + earlier[x.chain_from].run.name + ")");
  } else if (e.has("initial_state_file")) {
    x.initial_state_file = spec_path(e.at("initial_state_file"), dir);
  } else if (!x.config.initial_state_from.empty()) {
    throw e.error("the case starts from a learned state (initial_state_from: " + x.config.initial_state_from +
                  "): name the experiment it comes from (initial_state_from) or a file (initial_state_file)");
  }
}

Experiment read_experiment(const YamlNode& e, const std::vector<Experiment>& earlier, const std::filesystem::path& dir,
                           const experiment::Overrides& overrides) {
  e.only_keys({"name", "case", "controller", "cycles", "initial_state_from", "initial_state_file", "seed", "plant",
               "parameters"});
  Experiment x;
  x.line = e.line();
  x.name = e.string("name");
  for (const Experiment& o : earlier)
    if (o.name == x.name) throw e.at("name").error("two experiments of this name");
  x.config = experiment::load_case(spec_path(e.at("case"), dir), overrides);
  const experiment::ControllerRun* run = x.config.find(e.string("controller"));
  if (run == nullptr) throw e.at("controller").error("not a controller of " + x.config.file.string());
  x.run = *run;
  x.run.long_run_cycles = 0;
  if (e.has("cycles")) {
    x.run.cycles = static_cast<int>(e.integer("cycles"));
    if (x.run.cycles < 1 || x.run.cycles > 1000) throw e.at("cycles").error("must be in [1, 1000]");
  }
  if (e.has("seed")) x.config.seed = static_cast<std::uint64_t>(e.integer("seed"));
  if (e.has("plant")) apply_plant_overrides(e.at("plant"), x.config.plant);
  if (e.has("parameters")) {
    experiment::apply_controller_yaml(e.at("parameters"), x.run.config);
    experiment::validate_controller_config(x.run.config, e.at("parameters"));
  }
  read_initial_state(e, earlier, dir, x);
  x.robot = model::load_urdf(x.config.urdf.string());
  x.reference = experiment::make_reference(x.config, experiment::joint_limits_from_model(x.robot));
  return x;
}

// The recorded samples must lie on the experiment's control grid, inside its reference.
void check_recorded_grid(const YamlNode& t, const Target& target, const Experiment& x) {
  const double rate = x.config.control_rate_hz;
  for (std::size_t k = 0; k < target.recorded.t.size(); ++k) {
    const double index = target.recorded.t[k] * rate;
    if (std::abs(index - std::round(index)) > 1e-3 || index < -0.5 ||
        std::llround(index) >= static_cast<long long>(x.reference.size()))
      throw t.at("file").error("sample t = " + params::format_number(target.recorded.t[k]) +
                               " s is not a control sample of experiment '" + x.name + "' (" +
                               params::format_number(rate) + " Hz, " + params::format_number(x.reference.duration()) +
                               " s)");
  }
}

void read_series_target(const YamlNode& t, const Experiment& x, const std::filesystem::path& dir, Target& target) {
  target.kind = TargetKind::TimeSeries;
  target.file = spec_path(t.at("file"), dir);
  target.recorded = read_recorded_series(target.file);
  check_recorded_grid(t, target, x);
  const YamlNode ch = t.at("channels");
  if (!ch.is_map() || ch.size() == 0) throw ch.error("expected a non-empty mapping channel: weight");
  for (const std::string& name : ch.keys()) {
    const YamlNode w = ch.at(name);
    const std::optional<Channel> c = parse_channel(name, false);
    if (!c) throw w.error("not a channel (J<n>_ref|_meas|_err|_u|_u_fuzzy|_u_net, X|Y|Z_ref|_meas|_err)");
    if (c->tool && !x.reference.cartesian)
      throw w.error("experiment '" + x.name + "' is a joint-space case: it produces no tool channel");
    if (!target.recorded.columns.count(name)) throw w.error("no such column in " + target.file.string());
    const double weight = w.number();
    if (!(weight > 0.0)) throw w.error("a weight must be > 0");
    target.channels.emplace_back(*c, weight);
  }
}

void read_metric_target(const YamlNode& t, const Experiment& x, Target& target) {
  target.kind = TargetKind::Metric;
  const YamlNode ch = t.at("channel");
  const std::optional<Channel> c = parse_channel(ch.string(), true);
  if (!c) throw ch.error("not a metrics channel (J1..J6, X, Y, Z)");
  if (c->tool && !x.reference.cartesian) throw ch.error("experiment '" + x.name + "' produces no tool channel");
  target.metric_channel = *c;
  const std::string metric = t.string("metric");
  if (metric != "rms_error" && metric != "max_abs_error")
    throw t.at("metric").error("expected rms_error or max_abs_error");
  target.rms = metric == "rms_error";
  target.value = t.number("value");
  if (!(target.value > 0.0)) throw t.at("value").error("a published metric must be > 0 (the fit is on its log)");
  target.weight = t.number_or("weight", 1.0);
  if (!(target.weight > 0.0)) throw t.at("weight").error("must be > 0");
}

}  // namespace

std::vector<Experiment> read_experiments_block(const YamlNode& list, const std::filesystem::path& dir,
                                               const experiment::Overrides& overrides) {
  if (!list.is_sequence() || list.size() == 0) throw list.error("expected a non-empty list of experiments");
  std::vector<Experiment> out;
  for (const YamlNode& e : list.items()) out.push_back(read_experiment(e, out, dir, overrides));
  return out;
}

std::vector<Target> read_targets_block(const YamlNode& list, const std::vector<Experiment>& experiments,
                                       const std::filesystem::path& dir) {
  if (!list.is_sequence() || list.size() == 0) throw list.error("expected a non-empty list of targets");
  std::vector<Target> out;
  for (const YamlNode& t : list.items()) {
    t.only_keys({"kind", "experiment", "cycle", "file", "channels", "channel", "metric", "value", "weight"});
    Target target;
    target.line = t.line();
    target.experiment = static_cast<std::size_t>(find_experiment(experiments, t.at("experiment")));
    const Experiment& x = experiments[target.experiment];
    target.cycle = static_cast<int>(t.integer_or("cycle", x.run.cycles));
    if (target.cycle < 1 || target.cycle > x.run.cycles)
      throw t.at("cycle").error("experiment '" + x.name + "' runs cycles 1.." + std::to_string(x.run.cycles));
    const std::string kind = t.string("kind");
    if (kind == "timeseries") {
      if (t.has("channel") || t.has("metric") || t.has("value"))
        throw t.error("a timeseries target has channels: and file:");
      read_series_target(t, x, dir, target);
    } else if (kind == "metric") {
      if (t.has("channels") || t.has("file")) throw t.error("a metric target has channel:, metric: and value:");
      read_metric_target(t, x, target);
    } else {
      throw t.at("kind").error("expected timeseries or metric");
    }
    out.push_back(std::move(target));
  }
  return out;
}

}  // namespace spec_detail

}  // namespace armbench::identify
