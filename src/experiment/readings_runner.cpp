#include "experiment/readings_runner.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <thread>

#include "control/controller_factory.hpp"
#include "control/core/composed_controller.hpp"
#include "experiment/case_config.hpp"
#include "experiment/controller_yaml.hpp"
#include "experiment/metrics.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/readings_health.hpp"
#include "experiment/reference.hpp"
#include "experiment/results_format.hpp"
#include "experiment/simulation_runner.hpp"
#include "experiment/staging_dir.hpp"
#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"
#include "plant/robot_plant.hpp"

namespace armbench::experiment {
namespace fs = std::filesystem;
namespace {

struct Row {
  std::string id, title, candidate, verdict, controller;
  bool chosen = false, trace = false;
  control::ControllerConfig config;
  HealthFigures health;
  double j3_rms_last = 0.0;
  std::string trace_csv;
};

std::vector<Row> rows_of_reading(const YamlNode& r, const CaseConfig& base) {
  r.only_keys({"id", "title", "controllers", "candidates"});
  std::vector<Row> rows;
  const YamlNode controllers = r.at("controllers");
  for (const YamlNode& cand : r.at("candidates").items()) {
    cand.only_keys({"name", "chosen", "trace", "verdict", "parameters"});
    for (const YamlNode& c : controllers.items()) {
      const ControllerRun* run = base.find(c.string());
      if (run == nullptr) throw c.error("controller not in the base case");
      Row row;
      row.id = r.string("id");
      row.title = r.string("title");
      row.candidate = cand.string("name");
      row.verdict = cand.string("verdict");
      row.controller = run->name;
      row.chosen = cand.boolean_or("chosen", false);
      row.trace = cand.boolean_or("trace", false) && run->name == "sfrbfnc";
      row.config = run->config;
      if (cand.has("parameters")) apply_controller_yaml(cand.at("parameters"), row.config);
      validate_controller_config(row.config, cand);
      control::make_controller(row.config);  // construction errors surface before the run
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

double smallest_width(const control::NetworkState& n, std::size_t hidden) {
  const auto P = static_cast<std::size_t>(n.theta.size());
  if (P < hidden || hidden == 0) return 0.0;
  return n.theta.tail(static_cast<Eigen::Index>(hidden)).minCoeff();
}

void run_row(Row& row, int cycles, const model::RobotModel& robot, const model::ActuatorSet& actuators,
             const plant::PlantOptions& popt, const ReferenceTable& ref) {
  plant::RobotPlant plant(robot, actuators, popt);
  std::unique_ptr<control::Controller> owner = control::make_controller(row.config);
  auto* cc = dynamic_cast<control::ComposedController*>(owner.get());
  if (cc == nullptr) throw std::logic_error("readings: not a composed controller");
  const bool network = row.config.kind == control::ControllerKind::Sfrbfnc;
  HealthRecorder rec(row.config, network);
  std::vector<double> activity(ref.size()), mu(ref.size()), width(ref.size());
  std::ostringstream trace;
  trace << "cycle,k,t,u_R1,u_R2,u_R3,u_R4,u_R5,mu,min_width,max_activation\n";
  for (int c = 1; c <= cycles; ++c) {
    const CycleRecord r = run_cycle(plant, *cc, ref, row.controller, c, [&](std::size_t k) {
      activity[k] = cc->compensator_activity();
      mu[k] = cc->learned_state().network.mu;
      width[k] = row.trace ? smallest_width(cc->learned_state().network, row.config.rbfn.hidden) : 0.0;
    });
    for (std::size_t k = 0; k < r.size(); ++k) {
      rec.add_sample(r.network[k].data(), activity[k], mu[k]);
      if (!row.trace) continue;
      char line[320];
      const auto& u = r.network[k];
      std::snprintf(line, sizeof line, "%d,%zu,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", c, k, r.t[k], u[0],
                    u[1], u[2], u[3], u[4], mu[k], width[k], activity[k]);
      trace << line;
    }
    rec.end_cycle(cc->learned_state().network, cc->learned_state().rule_tables);
    if (c == cycles) row.j3_rms_last = compute_metrics("case1", r)[2].rms_error;
  }
  row.health = rec.figures();
  if (row.trace) row.trace_csv = trace.str();
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string csv_text(const std::vector<Row>& rows) {
  std::string s =
      "reading,title,candidate,chosen,controller,active_fraction,saturated_fraction,widths_at_min,min_width,"
      "mu_at_max_fraction,mu_final,change_first_last_V,variation_last,rms_last_V,network_verdict,"
      "pinned_consequents,table_change_c1_c2,table_change_last,rules_verdict,j3_rms_last_deg\n";
  for (const Row& r : rows) {
    const HealthFigures& h = r.health;
    s += r.id + "," + r.title + "," + r.candidate + "," + (r.chosen ? "yes" : "no") + "," + r.controller + "," +
         fmt(h.active_fraction) + "," + fmt(h.saturated_fraction) + "," + std::to_string(h.widths_at_min) + "," +
         fmt(h.min_width) + "," + fmt(h.mu_at_max_fraction) + "," + fmt(h.mu_final) + "," + fmt(h.change_first_last) +
         "," + fmt(h.variation_last) + "," + fmt(h.rms_last) + "," + network_verdict(h) + "," +
         fmt(h.pinned_consequents) + "," + fmt(h.table_change_first) + "," + fmt(h.table_change_last) + "," +
         rules_verdict(h) + "," + fmt(r.j3_rms_last) + "\n";
  }
  return s;
}

std::string markdown_text(const std::vector<Row>& rows, const fs::path& file, int cycles, const Overrides& overrides) {
  std::string with;
  for (const std::string& t : override_texts(overrides)) with += (with.empty() ? "" : ", ") + ("`--set " + t + "`");
  std::string s = "# Readings comparison (generated by `armbench readings`)\n\nFrom `" + file.filename().string() +
                  "`" + (with.empty() ? "" : " with " + with + " on the base case") +
                  ": every candidate of docs/readings.md on Case 1, " + std::to_string(cycles) +
                  " learning cycles from the empty state, the other readings as chosen. Network criteria "
                  "H1-H6 (docs/readings.md, protocol step 3) over all cycles; the J3 RMS of the last cycle "
                  "is shown for information and is not used by the protocol.\n\n"
                  "| reading | candidate | chosen | steps 1-2 | controller | active | saturated | widths at min "
                  "| mu at max | change c1-cN (V) | variation | RMS u_R (V) | network | pinned rules | table change "
                  "c1-c2 / last | rules | J3 RMS (deg, info) "
                  "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const HealthFigures& h = r.health;
    const bool n = h.has_network;
    s += "| " + r.id + " " + r.title + " | " + r.candidate + " | " + (r.chosen ? "**yes**" : "") + " | " + r.verdict +
         " | " + r.controller + " | " + (n ? fmt(h.active_fraction) : "-") + " | " +
         (n ? fmt(h.saturated_fraction) : "-") + " | " + (n ? std::to_string(h.widths_at_min) : "-") + " | " +
         (n ? fmt(h.mu_at_max_fraction) : "-") + " | " + (n ? fmt(h.change_first_last) : "-") + " | " +
         (n ? fmt(h.variation_last) : "-") + " | " + (n ? fmt(h.rms_last) : "-") + " | " + network_verdict(h) + " | " +
         fmt(h.pinned_consequents) + " | " + fmt(h.table_change_first) + " / " + fmt(h.table_change_last) + " | " +
         rules_verdict(h) + " | " + fmt(r.j3_rms_last) + " |\n";
  }
  return s;
}

void run_all(std::vector<Row>& rows, int cycles, const CaseConfig& base, int jobs, bool quiet) {
  const model::RobotModel robot = model::load_urdf(base.urdf.string());
  const model::ActuatorSet actuators = load_case_actuators(base);
  const ReferenceTable ref = make_reference(base, joint_limits_from_model(robot));
  plant::PlantOptions popt = base.plant;
  popt.noise_seed = base.seed;
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(rows.size());
  auto worker = [&] {
    for (std::size_t i = next++; i < rows.size(); i = next++) {
      try {
        run_row(rows[i], cycles, robot, actuators, popt, ref);
        if (!quiet)
          std::cerr << "[readings] " << rows[i].id << " " << rows[i].candidate << " " << rows[i].controller << ": "
                    << network_verdict(rows[i].health) << "\n";
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, jobs); ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

std::size_t run_readings(const ReadingsOptions& opt) {
  const YamlNode doc = YamlNode::load_file(opt.file.string());
  doc.only_keys({"base_case", "cycles", "readings"});
  const CaseConfig base = load_case(opt.file.parent_path() / doc.string("base_case"), opt.overrides);
  const long cycles = doc.integer("cycles");
  if (cycles < 2 || cycles > 100) throw doc.at("cycles").error("cycles must be 2..100");
  std::vector<Row> rows;
  for (const YamlNode& r : doc.at("readings").items()) {
    std::vector<Row> more = rows_of_reading(r, base);
    for (Row& row : more) rows.push_back(std::move(row));
  }
  check_output_target(opt.out, OutputKind::readings, opt.force, {opt.file, base.file, base.urdf, base.actuators});
  run_all(rows, static_cast<int>(cycles), base, opt.jobs, opt.quiet);
  StagingDir staging(opt.out);
  write_file_atomically(staging.path() / kReadingsCsvFileName, csv_text(rows));
  write_file_atomically(staging.path() / kReadingsMarkdownFileName,
                        markdown_text(rows, opt.file, static_cast<int>(cycles), opt.overrides));
  for (const Row& r : rows)
    if (r.trace)
      write_file_atomically(staging.path() / (std::string(kReadingsTracePrefix) + r.id + "_" + r.candidate + ".csv"),
                            r.trace_csv);
  write_output_manifest(staging.path(), OutputKind::readings, "readings_file", opt.file);
  staging.commit();
  return rows.size();
}

}  // namespace armbench::experiment
