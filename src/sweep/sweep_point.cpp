// Preparing and running the points of a sweep (see sweep_point.hpp).
#include "sweep/sweep_point.hpp"

#include <map>
#include <sstream>

#include "control/controller_factory.hpp"
#include "control/controller_schema.hpp"
#include "experiment/case_runner.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/metrics.hpp"
#include "experiment/simulation_runner.hpp"
#include "model/actuator_schema.hpp"
#include "plant/plant_options_schema.hpp"
#include "sweep/classification.hpp"
#include "sweep/sweep_table.hpp"

namespace armbench::sweep {
namespace {

namespace fs = std::filesystem;
using experiment::Overrides;

Overrides joined(std::initializer_list<const Overrides*> parts) {
  Overrides out;
  for (const Overrides* p : parts) out.insert(out.end(), p->begin(), p->end());
  return out;
}

bool starts_with(const std::string& s, std::string_view p) { return s.compare(0, p.size(), p) == 0; }

// Keys that leave the case's reference as it is (the trajectory, rate and URDF are not touched).
bool keeps_reference(const experiment::Override& o) {
  return starts_with(o.key, "plant.") || starts_with(o.key, "parameters.") || starts_with(o.key, "controllers.") ||
         o.key == "seed" || o.key == "model.actuators";
}

// The value a relative distribution multiplies: the key's value in the first case.
double nominal_of(const experiment::CaseConfig& cfg, const model::ActuatorSet& acts, const std::string& key) {
  if (starts_with(key, "plant.actuators.")) return model::actuator_schema().get(acts, key.substr(16));
  if (starts_with(key, "plant.")) return plant::plant_options_schema().get(cfg.plant, key.substr(6));
  const auto& schema = control::controller_schema();
  if (starts_with(key, "parameters.")) return schema.get(cfg.controllers.front().config, key.substr(11));
  const std::size_t dot = key.find('.', 12);
  const std::string name = key.substr(12, dot - 12);
  std::string rest = key.substr(dot + 1);
  if (starts_with(rest, "parameters.")) rest = rest.substr(11);
  const experiment::ControllerRun* run = cfg.find(name);
  if (run == nullptr) throw params::ParameterError(key, "", "controller not in the first case");
  if (schema.find(rest.substr(0, rest.find('['))) == nullptr) rest = name + "." + rest;
  return schema.get(run->config, rest);
}

void resolve_nominals(SweepSpec& spec) {
  bool any = false;
  for (const SampledParameter& p : spec.sampled) any = any || p.relative;
  if (!any) return;
  const experiment::CaseConfig base =
      experiment::load_case(spec.cases.front().file, joined({&spec.overrides, &spec.cases.front().overrides}));
  const model::ActuatorSet acts = experiment::load_case_actuators(base);
  for (SampledParameter& p : spec.sampled) {
    if (!p.relative) continue;
    try {
      p.nominal = nominal_of(base, acts, p.keys.front());
    } catch (const params::ParameterError& e) {
      throw ConfigError(spec.file.string(), p.line, p.name, "", std::string("relative: ") + e.what());
    }
  }
}

// Shared immutable inputs of the points: robot models by URDF, references by case and overrides.
struct Caches {
  std::map<std::string, std::shared_ptr<const model::RobotModel>> robots;
  std::map<std::string, std::shared_ptr<const experiment::ReferenceTable>> refs;
};

std::vector<experiment::ControllerRun> select_runs(const SweepSpec& spec, const SweepCase& c,
                                                   const experiment::CaseConfig& cfg) {
  std::vector<experiment::ControllerRun> runs;
  if (c.controllers.empty()) runs = cfg.controllers;
  for (const std::string& name : c.controllers) {
    const experiment::ControllerRun* r = cfg.find(name);
    if (r == nullptr)
      throw ConfigError(spec.file.string(), c.line, "controllers", name, "not a controller of " + c.file.string());
    runs.push_back(*r);
  }
  for (experiment::ControllerRun& r : runs) {
    if (!spec.long_runs) r.long_run_cycles = 0;
    control::make_controller(r.config);  // construction errors before anything runs
  }
  return runs;
}

int chain_source(const SweepSpec& spec, std::size_t ci, const std::vector<PreparedCase>& earlier,
                 const PreparedCase& pc) {
  if (pc.cfg.initial_state_from.empty()) return -1;
  for (std::size_t k = earlier.size(); k-- > 0;) {
    if (earlier[k].cfg.name != pc.cfg.initial_state_from) continue;
    for (const experiment::ControllerRun& r : pc.runs)
      if (earlier[k].cfg.find(r.name) == nullptr ||
          std::none_of(earlier[k].runs.begin(), earlier[k].runs.end(), [&](const auto& e) { return e.name == r.name; }))
        throw ConfigError(spec.file.string(), spec.cases[ci].line, "controllers", r.name,
                          "starts from the learned state of " + pc.cfg.initial_state_from + ", which does not run it");
    return static_cast<int>(k);
  }
  throw ConfigError(spec.file.string(), spec.cases[ci].line, "case", pc.cfg.file.string(),
                    "starts from a learned state (initial_state_from: " + pc.cfg.initial_state_from +
                        ") that no earlier case of the sweep saves: list that case before it, or set "
                        "initial_state_from: '' in the entry's set");
}

PreparedPoint prepare_point(const SweepSpec& spec, std::size_t index, Caches& caches) {
  PreparedPoint pp;
  pp.point = make_point(spec, index);
  pp.overrides = joined({&spec.overrides, &pp.point.overrides});
  for (std::size_t ci = 0; ci < spec.cases.size(); ++ci) {
    const SweepCase& c = spec.cases[ci];
    PreparedCase pc;
    const Overrides ov = joined({&spec.overrides, &c.overrides, &pp.point.overrides});
    pc.cfg = experiment::load_case(c.file, ov);
    pc.actuators = experiment::load_case_actuators(pc.cfg);
    pc.runs = select_runs(spec, c, pc.cfg);
    auto& robot = caches.robots[pc.cfg.urdf.string()];
    if (!robot) robot = std::make_shared<const model::RobotModel>(model::load_urdf(pc.cfg.urdf.string()));
    pc.robot = robot;
    std::string ref_key = std::to_string(ci);
    for (const experiment::Override& o : ov)
      if (!keeps_reference(o)) ref_key.append("\n").append(experiment::override_text(o));
    auto& ref = caches.refs[ref_key];
    if (!ref)
      ref = std::make_shared<const experiment::ReferenceTable>(
          experiment::make_reference(pc.cfg, experiment::joint_limits_from_model(*robot)));
    pc.ref = ref;
    pc.chain_from = chain_source(spec, ci, pp.cases, pc);
    pp.cases.push_back(std::move(pc));
  }
  return pp;
}

std::string values_text(const SweepPoint& p) {
  std::string s;
  for (const std::string& v : p.values) s.append(s.empty() ? "" : ", ").append(v);
  return s;
}

}  // namespace

PreparedSweep prepare_sweep(const fs::path& sweep_file) {
  PreparedSweep s;
  s.spec = load_sweep(sweep_file);
  resolve_nominals(s.spec);
  s.columns = axis_columns(s.spec);
  const std::size_t n = point_count(s.spec);
  s.points.reserve(n);
  Caches caches;
  for (std::size_t i = 0; i < n; ++i) {
    try {
      s.points.push_back(prepare_point(s.spec, i, caches));
    } catch (const ConfigError& e) {
      if (e.file() == sweep_file.string()) throw;
      throw ConfigError(sweep_file.string(), 0, "point " + std::to_string(i), values_text(make_point(s.spec, i)),
                        e.what());
    }
  }
  s.input_files.push_back(sweep_file);
  for (const PreparedCase& c : s.points.front().cases)
    for (const fs::path& f : experiment::case_input_paths(c.cfg, std::nullopt)) s.input_files.push_back(f);
  return s;
}

}  // namespace armbench::sweep
