#include "experiment/case_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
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
#include "experiment/resolved_config.hpp"
#include "experiment/results_format.hpp"
#include "experiment/simulation_runner.hpp"
#include "experiment/staging_dir.hpp"
#include "experiment/timeseries_csv.hpp"
#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"
#include "plant/robot_plant.hpp"

namespace armbench::experiment {

namespace fs = std::filesystem;

namespace {

// One controller's run: its cycles in sequence on its own plant.
struct Job {
  const ControllerRun* run = nullptr;
  std::optional<fs::path> initial_state;
  // results
  std::vector<CycleRecord> cycles;
  std::string learned_reported, learned_final;
  std::string learned_last;  ///< with a monitor: after the last completed cycle (what a stop writes)
  bool stopped = false;      ///< the monitor stopped this job
  std::exception_ptr error;
};

// Everything run_case decides from its inputs before anything runs.
struct PreparedCase {
  CaseConfig cfg;
  std::vector<ControllerRun> selected;
  model::RobotModel robot;
  model::ActuatorSet actuators;
  ReferenceTable ref;
  std::optional<fs::path> state_dir;
  std::vector<Job> jobs;              ///< one per selected controller, pointing into `selected`
  std::vector<fs::path> input_files;  ///< for the manifest
};

// Progress lines on stderr, one at a time from any thread.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet) {}
  void line(const std::string& text) {
    if (quiet_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    std::cerr << text << std::endl;
  }

 private:
  bool quiet_;
  std::mutex mutex_;
};

std::string rms_summary(const std::string& case_name, const CycleRecord& rec) {
  const std::vector<MetricsRow> m = compute_metrics(case_name, rec);
  std::string s;
  char buf[64];
  for (std::size_t j = 0; j < kNumPaperJoints; ++j) {
    std::snprintf(buf, sizeof buf, "%s%s %.4f %s", j ? ", " : "", m[j].channel.c_str(), m[j].rms_error,
                  m[j].unit.c_str());
    s += buf;
  }
  return s;
}

/// `p` as it will read once the staging tree holding it is published (RunOptions).
std::string published(const RunOptions& opt, const fs::path& p) {
  std::string s = p.string();
  const std::string root = opt.staged_root.string();
  if (root.empty() || s.compare(0, root.size(), root) != 0) return s;
  return opt.published_root.string() + s.substr(root.size());
}

// The case's controllers, or those named by --controllers, with --cycles applied.
std::vector<ControllerRun> select_controllers(const CaseConfig& cfg, const fs::path& case_yaml, const RunOptions& opt) {
  std::vector<ControllerRun> selected;
  if (opt.controllers.empty()) selected = cfg.controllers;
  for (const std::string& name : opt.controllers) {
    const ControllerRun* r = cfg.find(name);
    if (r == nullptr)
      throw ConfigError(case_yaml.string(), 0, "controllers", name, "controller not in this case file (--controllers)");
    selected.push_back(*r);
  }
  if (opt.cycles) {
    if (*opt.cycles < 1) throw std::invalid_argument("--cycles must be >= 1");
    for (ControllerRun& r : selected) {
      r.cycles = *opt.cycles;
      r.long_run_cycles = 0;
    }
  }
  return selected;
}

// Everything that can be wrong with the input is found here, before anything runs.
void prepare(const fs::path& case_yaml, const RunOptions& opt, PreparedCase& p) {
  p.cfg = load_case(case_yaml, opt.overrides);
  if (opt.seed) p.cfg.seed = *opt.seed;
  if (opt.actuators) p.cfg.actuators = *opt.actuators;
  p.selected = select_controllers(p.cfg, case_yaml, opt);
  p.robot = model::load_urdf(p.cfg.urdf.string());
  p.actuators = load_case_actuators(p.cfg);
  p.ref = make_reference(p.cfg, joint_limits_from_model(p.robot));
  p.state_dir = initial_state_dir(p.cfg, opt.out, opt.initial_state_dir, false);
  p.jobs.resize(p.selected.size());
  p.input_files = {p.cfg.file, p.cfg.urdf, p.cfg.actuators};
  for (std::size_t i = 0; i < p.selected.size(); ++i) {
    p.jobs[i].run = &p.selected[i];
    if (p.state_dir) {
      const fs::path f = initial_state_file(p.cfg, *p.state_dir, p.selected[i].name);
      p.jobs[i].initial_state = f;
      p.input_files.push_back(f);
    }
    control::make_controller(p.selected[i].config);  // construction errors surface before the run
  }
}

// One job: run_controller_cycles with the case's initial state and progress lines. Exceptions are
// kept for the caller.
void run_job(const PreparedCase& p, const plant::PlantOptions& popt, Progress& progress, RunMonitor* monitor,
             Job& job) {
  try {
    const ControllerRun& run = *job.run;
    std::function<void(control::Controller&)> load;
    if (job.initial_state) load = [&](control::Controller& c) { load_initial_state(c, p.cfg, *job.initial_state); };
    ControllerCycles out = run_controller_cycles(
        p.robot, p.actuators, popt, p.ref, run, load,
        [&](const CycleRecord& r) {
          progress.line("[" + p.cfg.name + "] " + run.name + " cycle " + std::to_string(r.cycle) + "/" +
                        std::to_string(run.total_cycles()) + ": RMS " + rms_summary(p.cfg.name, r));
          if (monitor) monitor->on_cycle(r, compute_metrics(p.cfg.name, r));
        },
        monitor);
    job.cycles = std::move(out.cycles);
    job.learned_reported = std::move(out.learned_reported);
    job.learned_final = std::move(out.learned_final);
    job.learned_last = std::move(out.learned_last);
    job.stopped = out.stopped;
  } catch (...) {
    job.error = std::current_exception();
  }
}

// Runs every job on up to `jobs` threads, longest first so two threads finish together; the order
// does not affect any output. Rethrows the first job's error (in case-file order).
void run_jobs(PreparedCase& p, const plant::PlantOptions& popt, Progress& progress, RunMonitor* monitor, int jobs) {
  std::vector<std::size_t> order(p.jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p.jobs[a].run->total_cycles() > p.jobs[b].run->total_cycles();
  });
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < order.size(); i = next++) run_job(p, popt, progress, monitor, p.jobs[order[i]]);
  };
  const int nthreads = std::max(1, std::min<int>(jobs, static_cast<int>(p.jobs.size())));
  if (nthreads == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    threads.reserve(static_cast<std::size_t>(nthreads));
    for (int t = 0; t < nthreads; ++t) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
  }
  for (const Job& j : p.jobs)
    if (j.error) std::rethrow_exception(j.error);
}

// Time series, learned state and metrics into `dir`, in the case file's controller order.
CaseResult write_outputs(const PreparedCase& p, const fs::path& dir) {
  CaseResult result;
  result.case_name = p.cfg.name;
  for (const Job& j : p.jobs) {
    result.reported_cycles[j.run->name] = j.run->cycles;
    for (const CycleRecord& rec : j.cycles) {
      write_timeseries_csv(dir / timeseries_file_name(rec.controller, rec.cycle), rec);
      std::vector<MetricsRow> rows = compute_metrics(p.cfg.name, rec);
      for (MetricsRow& row : rows) row.reported = rec.cycle == j.run->cycles;
      result.rows.insert(result.rows.end(), rows.begin(), rows.end());
      result.simulated_time_s += p.ref.duration();
    }
    // A stopped run keeps what was learned up to its last completed cycle.
    const std::string& learned = j.learned_reported.empty() ? j.learned_last : j.learned_reported;
    write_file_atomically(learned_state_file(dir, j.run->name), learned);
    if (j.stopped) result.stopped_early = true;
    if (!j.learned_final.empty())
      write_file_atomically(dir / final_learned_state_file_name(j.run->name), j.learned_final);
  }
  write_metrics_csv(dir / kMetricsFileName, result.rows);
  return result;
}

void write_case_manifest(const PreparedCase& p, const CaseResult& result, const RunOptions& opt, const fs::path& dir) {
  ManifestInputs mi;
  mi.case_name = p.cfg.name;
  mi.input_files = p.input_files;
  mi.seed = p.cfg.seed;
  mi.wall_time_s = result.wall_time_s;
  mi.simulated_time_s = result.simulated_time_s;
  mi.extra_versions["bullet (btGetVersion)"] = bullet_runtime_version();
  for (const Job& j : p.jobs) mi.controllers.push_back(j.run->name);
  mi.argv = opt.argv;
  mi.resolved_configuration = resolved_configuration(p.cfg, p.selected, p.actuators);
  nlohmann::json manifest = make_manifest(mi);
  if (!p.cfg.overrides.empty()) manifest["overrides"] = override_texts(p.cfg.overrides);  // --set, in order
  manifest["armbench_output"] = "run";  // what the --out policy recognises (output_policy.hpp)
  manifest["reported_cycles"] = result.reported_cycles;
  manifest["control_rate_hz"] = p.cfg.control_rate_hz;
  manifest["physics_dt"] = p.cfg.plant.physics_dt;
  if (p.state_dir) manifest["initial_state_from"] = published(opt, *p.state_dir);
  if (result.stopped_early) {
    manifest["stopped_early"] = true;
    for (const Job& j : p.jobs) manifest["completed_cycles"][j.run->name] = j.cycles.size();
  }
  for (auto& f : manifest["input_files"]) f["path"] = published(opt, f["path"].get<std::string>());
  write_file_atomically(dir / kManifestFileName, manifest.dump(2) + "\n");
}

}  // namespace

namespace {
std::string learned_state_text(const control::Controller& c) {
  std::ostringstream state;
  c.save_learned_state(state);
  return state.str();
}
}  // namespace

ControllerCycles run_controller_cycles(const model::RobotModel& robot, const model::ActuatorSet& actuators,
                                       const plant::PlantOptions& popt, const ReferenceTable& ref,
                                       const ControllerRun& run,
                                       const std::function<void(control::Controller&)>& load_state,
                                       const std::function<void(const CycleRecord&)>& after_cycle,
                                       RunMonitor* monitor) {
  ControllerCycles out;
  plant::RobotPlant plant(robot, actuators, popt);
  std::unique_ptr<control::Controller> controller = control::make_controller(run.config);
  if (load_state) load_state(*controller);
  RecordObserver live;
  if (monitor) {
    out.learned_last = learned_state_text(*controller);
    live = [monitor, n = ref.size()](const CycleRecord& rec) { return monitor->on_sample(rec, n); };
  }
  const int total = run.total_cycles();
  for (int c = 1; c <= total; ++c) {
    CycleRecord rec = run_cycle(plant, *controller, ref, run.name, c, {}, live);
    if (rec.size() < ref.size()) {  // stopped by the monitor: the cycle in progress is dropped
      out.stopped = true;
      break;
    }
    out.cycles.push_back(std::move(rec));
    if (c == run.cycles) out.learned_reported = learned_state_text(*controller);
    if (c == total && total != run.cycles) out.learned_final = learned_state_text(*controller);
    if (monitor) out.learned_last = learned_state_text(*controller);
    if (after_cycle) after_cycle(out.cycles.back());
  }
  return out;
}

void validate_case_inputs(const CaseConfig& cfg) {
  const model::RobotModel robot = model::load_urdf(cfg.urdf.string());
  load_case_actuators(cfg);
  make_reference(cfg, joint_limits_from_model(robot));
  for (const ControllerRun& r : cfg.controllers) control::make_controller(r.config);
}

CaseResult run_case(const fs::path& case_yaml, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  PreparedCase p;
  prepare(case_yaml, opt, p);
  plant::PlantOptions popt = p.cfg.plant;
  popt.noise_seed = p.cfg.seed;

  StagingDir staging(opt.out);  // outputs appear complete or not at all
  Progress progress(opt.quiet);
  run_jobs(p, popt, progress, opt.monitor, opt.jobs);

  CaseResult result = write_outputs(p, staging.path());
  result.dir = opt.out;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_case_manifest(p, result, opt, staging.path());
  if (opt.before_publish) opt.before_publish(staging.path());
  staging.commit();
  return result;
}

}  // namespace armbench::experiment
