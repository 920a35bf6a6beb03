#include "experiment/case_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "common/config_error.hpp"
#include "control/controller_factory.hpp"
#include "experiment/case_config.hpp"
#include "experiment/learned_state.hpp"
#include "experiment/manifest.hpp"
#include "experiment/reference.hpp"
#include "experiment/simulation_runner.hpp"
#include "experiment/staging_dir.hpp"
#include "experiment/timeseries_csv.hpp"
#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"
#include "plant/robot_plant.hpp"

namespace armbench::experiment {

namespace fs = std::filesystem;

namespace {

struct Job {
  const ControllerRun* run = nullptr;
  std::optional<fs::path> initial_state;
  // results
  std::vector<CycleRecord> cycles;
  std::string learned_reported, learned_final;
  std::exception_ptr error;
};

std::string rms_summary(const std::string& case_name, const CycleRecord& rec) {
  const std::vector<MetricsRow> m = compute_metrics(case_name, rec);
  std::string s;
  char buf[64];
  for (std::size_t j = 0; j < kNumPaperJoints; ++j) {
    std::snprintf(buf, sizeof buf, "%s%s %.4f", j ? ", " : "", m[j].channel.c_str(), m[j].rms_error);
    s += buf;
  }
  return s;
}

/// `p` as it will read once the staging tree holding it is published (RunOptions).
std::string published(const RunOptions& opt, const fs::path& p) {
  const std::string s = p.string(), root = opt.staged_root.string();
  if (root.empty() || s.compare(0, root.size(), root) != 0) return s;
  return opt.published_root.string() + s.substr(root.size());
}

}  // namespace

void validate_case_inputs(const CaseConfig& cfg) {
  const model::RobotModel robot = model::load_urdf(cfg.urdf.string());
  model::load_actuators(cfg.actuators.string());
  make_reference(cfg, joint_limits_from_model(robot));
  for (const ControllerRun& r : cfg.controllers) control::make_controller(r.config);
}

CaseResult run_case(const fs::path& case_yaml, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  CaseConfig cfg = load_case(case_yaml);
  if (opt.seed) cfg.seed = *opt.seed;

  // Controller selection and cycle override.
  std::vector<ControllerRun> selected;
  if (opt.controllers.empty()) {
    selected = cfg.controllers;
  } else {
    for (const std::string& name : opt.controllers) {
      const ControllerRun* r = cfg.find(name);
      if (r == nullptr)
        throw ConfigError(case_yaml.string(), 0, "controllers", name,
                          "controller not in this case file (--controllers)");
      selected.push_back(*r);
    }
  }
  if (opt.cycles) {
    if (*opt.cycles < 1) throw std::invalid_argument("--cycles must be >= 1");
    for (ControllerRun& r : selected) {
      r.cycles = *opt.cycles;
      r.long_run_cycles = 0;
    }
  }

  // Everything that can be wrong with the input is found here, before anything runs.
  const model::RobotModel robot = model::load_urdf(cfg.urdf.string());
  const model::ActuatorSet actuators = model::load_actuators(cfg.actuators.string());
  const ReferenceTable ref = make_reference(cfg, joint_limits_from_model(robot));
  std::optional<fs::path> state_dir =
      opt.initial_state_dir ? opt.initial_state_dir : resolve_initial_state_dir(cfg, opt.out);
  std::vector<Job> jobs(selected.size());
  std::vector<fs::path> inputs = {cfg.file, cfg.urdf, cfg.actuators};
  for (std::size_t i = 0; i < selected.size(); ++i) {
    jobs[i].run = &selected[i];
    if (state_dir) {
      const fs::path f = learned_state_file(*state_dir, selected[i].name);
      if (!fs::is_regular_file(f))
        throw ConfigError(cfg.file.string(), cfg.initial_state_line, "initial_state_from", f.string(),
                          "learned-state file not found (run the case it comes from first)");
      jobs[i].initial_state = f;
      inputs.push_back(f);
    }
    control::make_controller(selected[i].config);  // construction errors surface before the run
  }

  plant::PlantOptions popt = cfg.plant;
  popt.noise_seed = cfg.seed;

  StagingDir staging(opt.out);
  std::mutex progress_mutex;
  auto progress = [&](const std::string& line) {
    if (opt.quiet) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    std::cerr << line << std::endl;
  };

  auto run_job = [&](Job& job) {
    try {
      const ControllerRun& run = *job.run;
      plant::RobotPlant plant(robot, actuators, popt);
      std::unique_ptr<control::Controller> controller = control::make_controller(run.config);
      if (job.initial_state)
        load_learned_state_file(*controller, *job.initial_state, cfg.file.string(), cfg.initial_state_line,
                                "initial_state_from");
      const int total = run.total_cycles();
      for (int c = 1; c <= total; ++c) {
        job.cycles.push_back(run_cycle(plant, *controller, ref, run.name, c));
        progress("[" + cfg.name + "] " + run.name + " cycle " + std::to_string(c) + "/" + std::to_string(total) +
                 ": RMS " + rms_summary(cfg.name, job.cycles.back()));
        std::ostringstream state;
        if (c == run.cycles) {
          controller->save_learned_state(state);
          job.learned_reported = state.str();
        }
        if (c == total && total != run.cycles) {
          controller->save_learned_state(state);
          job.learned_final = state.str();
        }
      }
    } catch (...) {
      job.error = std::current_exception();
    }
  };

  // Longest jobs first so two threads finish together; the order does not affect any output.
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return jobs[a].run->total_cycles() > jobs[b].run->total_cycles();
  });
  std::atomic<std::size_t> next{0};
  const int nthreads = std::max(1, std::min<int>(opt.jobs, static_cast<int>(jobs.size())));
  auto worker = [&] {
    for (std::size_t i = next++; i < order.size(); i = next++) run_job(jobs[order[i]]);
  };
  if (nthreads == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int t = 0; t < nthreads; ++t) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
  }
  for (const Job& j : jobs)
    if (j.error) std::rethrow_exception(j.error);

  // Outputs, in the case file's controller order.
  CaseResult result;
  result.case_name = cfg.name;
  result.dir = opt.out;
  for (const Job& j : jobs) {
    result.reported_cycles[j.run->name] = j.run->cycles;
    for (const CycleRecord& rec : j.cycles) {
      write_timeseries_csv(staging.path() / timeseries_file_name(rec.controller, rec.cycle), rec);
      const auto rows = compute_metrics(cfg.name, rec);
      result.rows.insert(result.rows.end(), rows.begin(), rows.end());
      result.simulated_time_s += ref.duration();
    }
    write_file_atomically(learned_state_file(staging.path(), j.run->name), j.learned_reported);
    if (!j.learned_final.empty())
      write_file_atomically(staging.path() / ("learned_" + j.run->name + "_final.txt"), j.learned_final);
  }
  write_metrics_csv(staging.path() / "metrics.csv", result.rows);

  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  ManifestInputs mi;
  mi.case_name = cfg.name;
  mi.input_files = inputs;
  mi.seed = cfg.seed;
  mi.wall_time_s = result.wall_time_s;
  mi.simulated_time_s = result.simulated_time_s;
  mi.extra_versions["bullet (btGetVersion)"] = bullet_runtime_version();
  for (const Job& j : jobs) mi.controllers.push_back(j.run->name);
  mi.command_line = opt.command_line;
  nlohmann::json manifest = make_manifest(mi);
  manifest["armbench_output"] = "run";  // what the --out policy recognises (output_policy.hpp)
  manifest["reported_cycles"] = result.reported_cycles;
  manifest["control_rate_hz"] = cfg.control_rate_hz;
  manifest["physics_dt"] = cfg.plant.physics_dt;
  if (state_dir) manifest["initial_state_from"] = published(opt, *state_dir);
  for (auto& f : manifest["input_files"]) f["path"] = published(opt, f["path"].get<std::string>());
  write_file_atomically(staging.path() / "manifest.json", manifest.dump(2) + "\n");
  staging.commit();
  return result;
}

}  // namespace armbench::experiment
