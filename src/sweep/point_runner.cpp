// Running one prepared point: its table rows and manifest (see sweep_point.hpp).
#include <cstdio>
#include <map>
#include <sstream>

#include "experiment/case_runner.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/metrics.hpp"
#include "experiment/simulation_runner.hpp"
#include "sweep/classification.hpp"
#include "sweep/sweep_point.hpp"
#include "sweep/sweep_table.hpp"

namespace armbench::sweep {
namespace {

using experiment::CycleRecord;

void append_cycle_rows(const PreparedPoint& pp, const PreparedCase& pc, const experiment::ControllerRun& run,
                       const CycleRecord& rec, std::string& rows) {
  std::vector<experiment::MetricsRow> metrics = experiment::compute_metrics(pc.cfg.name, rec);
  const std::vector<Classification> classes = classify_cycle(rec);
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    metrics[i].reported = rec.cycle == run.cycles;
    char swings[64];
    if (metrics[i].control_tv)
      std::snprintf(swings, sizeof swings, "%.3f,%.3f", classes[i].error_swing_hz, classes[i].command_swing_hz);
    else
      std::snprintf(swings, sizeof swings, "%.3f,", classes[i].error_swing_hz);
    rows += table_row(pp.point.index, pp.point.values, experiment::format_metrics_row(metrics[i]),
                      behaviour_name(classes[i].behaviour), swings, "ok", "");
  }
}

// The rows of a cycle that did not finish: every channel, no numbers.
void append_failure_rows(const PreparedPoint& pp, const PreparedCase& pc, const experiment::ControllerRun& run,
                         int cycle, bool diverged, const std::string& error, std::string& rows) {
  CycleRecord empty;
  empty.controller = run.name;
  empty.cycle = cycle;
  empty.cartesian = pc.ref->cartesian;
  for (const experiment::MetricsRow& m : experiment::compute_metrics(pc.cfg.name, empty)) {
    const std::string metrics = m.case_name + "," + m.controller + "," + std::to_string(cycle) + "," +
                                (cycle == run.cycles ? "true" : "false") + "," + m.channel + "," + m.unit + ",,,,";
    rows += table_row(pp.point.index, pp.point.values, metrics, diverged ? "unstable" : "", ",",
                      diverged ? "diverged" : "failed", error);
  }
}

// `armbench run` commands that redo this point's case `pc` (into <dir>/<case name>).
std::string rerun_command(const PreparedPoint& pp, const PreparedCase& pc, bool long_runs) {
  std::vector<std::string> argv = {"armbench", "run", pc.cfg.file.string(), "--out",
                                   "sweep_point_" + std::to_string(pp.point.index) + "/" + pc.cfg.name};
  std::string names;
  for (const auto& r : pc.runs) names += (names.empty() ? "" : ",") + r.name;
  argv.insert(argv.end(), {"--controllers", names, "--no-render"});
  for (const experiment::Override& o : pc.cfg.overrides)
    argv.insert(argv.end(), {"--set", experiment::override_text(o)});
  if (!long_runs)
    for (const auto& r : pc.runs) argv.insert(argv.end(), {"--set", "controllers." + r.name + ".long_run_cycles=0"});
  return experiment::join_command_line(argv);
}

}  // namespace

PointResult run_point(const PreparedSweep& sweep, const PreparedPoint& pp) {
  PointResult res;
  nlohmann::json cases = nlohmann::json::array();
  std::vector<std::map<std::string, std::string>> learned(pp.cases.size());
  for (std::size_t ci = 0; ci < pp.cases.size(); ++ci) {
    const PreparedCase& pc = pp.cases[ci];
    plant::PlantOptions popt = pc.cfg.plant;
    popt.noise_seed = pc.cfg.seed;  // as run_case sets it
    nlohmann::json controllers = nlohmann::json::array();
    for (const experiment::ControllerRun& run : pc.runs) {
      int done = 0;
      std::string status = "ok", error;
      try {
        std::function<void(control::Controller&)> load;
        if (pc.chain_from >= 0) {
          const auto& from = learned[static_cast<std::size_t>(pc.chain_from)];
          const auto it = from.find(run.name);
          if (it == from.end())
            throw std::runtime_error("no learned state: " + run.name + " did not finish " + pc.cfg.initial_state_from);
          load = [&text = it->second](control::Controller& c) {
            std::istringstream in(text);
            c.load_learned_state(in);
          };
        }
        const experiment::ControllerCycles out = experiment::run_controller_cycles(
            *pc.robot, pc.actuators, popt, *pc.ref, run, load, [&](const CycleRecord& rec) {
              append_cycle_rows(pp, pc, run, rec, res.rows);
              res.simulated_time_s += pc.ref->duration();
              done = rec.cycle;
            });
        learned[ci][run.name] = out.learned_reported;
      } catch (const std::exception& e) {
        const bool diverged = dynamic_cast<const experiment::SimulationDiverged*>(&e) != nullptr;
        status = diverged ? "diverged" : "failed";
        error = e.what();
        res.failed = res.failed || !diverged;
        append_failure_rows(pp, pc, run, done + 1, diverged, error, res.rows);
      }
      controllers.push_back({{"name", run.name}, {"status", status}, {"error", error}, {"cycles_done", done}});
    }
    cases.push_back({{"case", pc.cfg.name},
                     {"file", pc.cfg.file.string()},
                     {"overrides", experiment::override_texts(pc.cfg.overrides)},
                     {"controllers", controllers},
                     {"rerun", rerun_command(pp, pc, sweep.spec.long_runs)}});
  }
  nlohmann::json values = nlohmann::json::object();
  for (std::size_t i = 0; i < sweep.columns.size(); ++i) values[sweep.columns[i]] = pp.point.values[i];
  res.manifest = {{"tool", "armbench"},
                  {"armbench_output", "sweep_point"},
                  {"sweep", sweep.spec.name},
                  {"sweep_sha256", sweep.spec.sha256},
                  {"point", pp.point.index},
                  {"values", values},
                  {"overrides", experiment::override_texts(pp.point.overrides)},
                  {"status", res.failed ? "failed" : "ok"},
                  {"cases", cases},
                  {"simulated_time_s", res.simulated_time_s}};
  return res;
}

}  // namespace armbench::sweep
