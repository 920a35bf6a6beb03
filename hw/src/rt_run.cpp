#include "rt_run.hpp"

#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "card_open.hpp"
#include "control/controller_factory.hpp"
#include "exit_codes.hpp"
#include "experiment/case_config.hpp"
#include "experiment/learned_state.hpp"
#include "experiment/manifest.hpp"
#include "experiment/metrics.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/reference.hpp"
#include "experiment/results_format.hpp"
#include "experiment/staging_dir.hpp"
#include "experiment/timeseries_csv.hpp"
#include "model/robot_model.hpp"
#include "output_check.hpp"
#include "pci8136_errors.h"
#include "pci8136_hardware.hpp"
#include "realtime.hpp"
#include "rt_loop.hpp"
#include "rt_overrides.hpp"
#include "rt_telemetry.hpp"
#include "supervisor.hpp"
#include "timing_stats.hpp"

namespace armbench::hw {

namespace fs = std::filesystem;
using experiment::JointSample;

namespace {

// Everything a run decides from its inputs, before the card is touched.
struct PreparedRun {
  experiment::CaseConfig cfg;
  std::string name;  ///< the controller
  experiment::ReferenceTable table;
  std::vector<JointSample> reference;  ///< what the loop follows, cut or held to --duration
  std::unique_ptr<control::Controller> controller;
  std::string learned_from;
  std::vector<fs::path> inputs;  ///< every file read: case, URDF, actuators, rt.yaml, learned state
};

// What the card and the loop gave.
struct RunOutcome {
  RealtimeStatus realtime;
  LoopResult loop;
  OutputCheck outputs;
  int code = kExitOk;
};

// The reference the loop follows: the case's table, cut to `duration` or its last sample held.
std::vector<JointSample> loop_reference(const experiment::ReferenceTable& table, std::optional<double> duration) {
  std::vector<JointSample> ref = table.joints;
  if (!duration) return ref;
  const auto samples = static_cast<std::size_t>(std::llround(*duration * table.rate_hz)) + 1;
  if (samples <= ref.size()) {
    ref.resize(samples);
  } else {
    ref.resize(samples, ref.back());
  }
  return ref;
}

std::string realtime_text(const RealtimeStatus& s, int priority) {
  std::ostringstream o;
  o << "SCHED_FIFO " << priority << ": " << (s.fifo ? "yes" : "no (" + s.fifo_error + ")")
    << "; mlockall: " << (s.memory_locked ? "yes" : "no (" + s.lock_error + ")");
  return o.str();
}

// --rate and --duration, the controller (default: the case's first) and the axis count, checked
// against the case and the wiring. Returns the case's entry for the controller.
const experiment::ControllerRun& check_options(const RtRunOptions& opt, experiment::CaseConfig& cfg,
                                               std::string& name) {
  if (opt.rate_hz) {
    if (!(*opt.rate_hz > 0) || !std::isfinite(*opt.rate_hz))
      throw ConfigError("--rate", 0, "", std::to_string(*opt.rate_hz), "must be a positive rate in Hz");
    cfg.control_rate_hz = *opt.rate_hz;
  }
  if (opt.duration && !(*opt.duration > 0 && std::isfinite(*opt.duration)))
    throw ConfigError("--duration", 0, "", std::to_string(*opt.duration), "must be a positive number of seconds");
  if (cfg.controllers.empty()) throw ConfigError(cfg.file.string(), 0, "controllers", "", "lists no controller");
  name = opt.controller.empty() ? cfg.controllers.front().name : opt.controller;
  const experiment::ControllerRun* run = cfg.find(name);
  if (run == nullptr)
    throw ConfigError(cfg.file.string(), 0, "controllers", name, "the case does not configure this controller");
  if (opt.hw.axes.size() != kNumJoints && opt.hw.axes.size() <= kMaxAxes)
    throw ConfigError(opt.hw.source_file, 0, "axes", std::to_string(opt.hw.axes.size()),
                      "a case needs exactly " + std::to_string(kNumJoints) + " axes (J1..J6)");
  return *run;
}

// The learned state exactly as the simulator runner finds it (`armbench run`): --initial-state
// DIR, else the case's initial_state_from next to the output directory; --fresh skips it.
// Returns where the state came from (for run.txt).
std::string load_initial_state(const RtRunOptions& opt, const experiment::CaseConfig& cfg, const std::string& name,
                               control::Controller& controller) {
  std::optional<fs::path> override_dir;
  if (!opt.initial_state.empty()) override_dir = opt.initial_state;
  const std::optional<fs::path> dir = experiment::initial_state_dir(cfg, opt.out, override_dir, opt.fresh);
  if (!dir) return "initial state";
  const fs::path file = experiment::initial_state_file(cfg, *dir, name);
  experiment::load_initial_state(controller, cfg, file);
  return file.string();
}

// Everything that can fail on bad input: config, case, reference, controller, learned state.
PreparedRun prepare(const RtRunOptions& opt) {
  PreparedRun p;
  p.cfg = experiment::load_case(opt.case_file, case_overrides(opt.overrides));
  const experiment::ControllerRun& run = check_options(opt, p.cfg, p.name);
  const model::RobotModel robot = model::load_urdf(p.cfg.urdf.string());
  p.table = experiment::make_reference(p.cfg, experiment::joint_limits_from_model(robot));
  p.reference = loop_reference(p.table, opt.duration);
  control::ControllerConfig ccfg = run.config;
  ccfg.sample_period = p.cfg.sample_period();
  p.controller = control::make_controller(ccfg);
  p.learned_from = load_initial_state(opt, p.cfg, p.name, *p.controller);
  p.controller->reset();
  p.inputs = {p.cfg.file, p.cfg.urdf, p.cfg.actuators, opt.hw.source_file};
  if (!opt.hw.actuators.empty()) p.inputs.emplace_back(opt.hw.actuators);
  if (p.learned_from != "initial state") p.inputs.emplace_back(p.learned_from);
  return p;
}

// manifest.json: what the --out policy recognises ("armbench_output": "rt") and the provenance.
void write_manifest(const fs::path& dir, const PreparedRun& run, const RtRunOptions& opt) {
  experiment::ManifestInputs mi;
  mi.case_name = run.cfg.name;
  mi.input_files = run.inputs;
  mi.seed = run.cfg.seed;
  mi.controllers = {run.name};
  mi.argv = opt.argv;
  nlohmann::json manifest = experiment::make_manifest(mi);
  manifest["armbench_output"] = experiment::output_kind_name(experiment::OutputKind::rt);
  manifest["program"] = "armbench-rt";
  if (!opt.overrides.empty()) manifest["overrides"] = experiment::override_texts(opt.overrides);  // --set, in order
  experiment::write_file_atomically(dir / experiment::kManifestFileName, manifest.dump(2) + "\n");
}

// The robot must rest within start_tolerance of the reference's first sample. Nothing is written.
int check_start_pose(Pci8136Hardware& hw, const HwConfig& config, const JointSample& start, std::ostream& err) {
  JointReadings first;
  if (const I16 rc = hw.read(first)) {
    err << "armbench-rt: error: reading the card failed: " << pci8136_error_name(rc) << " (" << rc << ")\n";
    return kExitCardIo;
  }
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const double off = std::abs(first.position[i] - start[i]);
    if (off > config.axes[i].start_tolerance) {
      err << "armbench-rt: error: " << config.axes[i].name << " is at " << first.position[i] << ", the case starts at "
          << start[i] << " (tolerance " << config.axes[i].start_tolerance
          << "): move the robot to the start pose first\n";
      return kExitBadInput;
    }
  }
  return kExitOk;
}

// The loop on the open card, then the read-back of the outputs it set to 0 V, then close.
RunOutcome run_on_card(Pci8136Hardware& hw, PreparedRun& run, const RtRunOptions& opt, TimingRecorder& timing,
                       experiment::CycleRecord& record, const volatile std::sig_atomic_t& stop, LiveFeed& feed,
                       std::ostream& err) {
  RunOutcome o;
  o.realtime = enter_realtime(opt.hw.rt_priority, opt.hw.lock_memory);
  if (!o.realtime.fifo || !o.realtime.memory_locked)
    err << "armbench-rt: warning: no real-time guarantees (" << realtime_text(o.realtime, opt.hw.rt_priority)
        << "); running best effort\n";
  Supervisor supervisor(opt.hw);
  o.loop =
      run_loop(hw, *run.controller, run.reference, supervisor, timing, record, stop, run.cfg.sample_period(), feed);
  o.outputs = check_outputs_zero(hw);
  hw.close();
  o.code = exit_code_after_stop(o.loop.trip.active() ? exit_code(o.loop.trip.reason) : kExitOk, o.outputs);
  return o;
}

std::string summary_text(const PreparedRun& run, const RunOutcome& o, const TimingSummary& ts, const HwConfig& hw) {
  std::ostringstream s;
  s << "case: " << run.cfg.name << "\ncontroller: " << run.name << "\nlearned state: " << run.learned_from
    << "\nrate_hz: " << run.cfg.control_rate_hz << "\ncycles: " << o.loop.cycles << " of " << run.reference.size()
    << "\noutcome: " << (o.loop.trip.active() ? describe(o.loop.trip, hw) : "completed")
    << "\noutputs_after_stop: " << describe(o.outputs, hw) << "\nexit_code: " << o.code
    << "\nrealtime: " << realtime_text(o.realtime, hw.rt_priority) << "\nperiod_jitter_p99_us: " << ts.jitter.p99
    << "\nperiod_jitter_max_us: " << ts.jitter.max << "\nexecution_max_us: " << ts.execution.max
    << "\noverruns: " << ts.overruns << "\n";
  if (o.loop.card_error != ERR_NoError)
    s << "card_error: " << pci8136_error_name(o.loop.card_error) << " (" << o.loop.card_error << ")\n";
  return s.str();
}

// Outside the loop: metrics, time series, timing, learned state and run.txt into the staging directory.
std::vector<experiment::MetricsRow> write_outputs(const fs::path& dir, PreparedRun& run,
                                                  experiment::CycleRecord& record, const TimingRecorder& timing,
                                                  const RunOutcome& o, const HwConfig& hw) {
  std::vector<experiment::MetricsRow> rows;
  if (record.cartesian) {
    for (std::size_t k = 0; k < record.size(); ++k) {
      record.tool_reference.push_back(k < run.table.tool_mm.size() ? run.table.tool_mm[k] : run.table.tool_mm.back());
      record.tool_measured.push_back(experiment::tool_point_mm(record.measured[k]));
    }
  }
  if (record.size() > 0) {
    rows = experiment::compute_metrics(run.cfg.name, record);
    for (experiment::MetricsRow& row : rows) row.reported = true;  // the one cycle a hardware run makes
    experiment::write_metrics_csv(dir / experiment::kMetricsFileName, rows);
    experiment::write_timeseries_csv(dir / experiment::timeseries_file_name(run.name, 1), record);
  }
  timing.write_summary_csv(dir / experiment::kTimingFileName);
  timing.write_cycles_csv(dir / experiment::kTimingCyclesFileName);
  experiment::save_learned_state_file(*run.controller, experiment::learned_state_file(dir, run.name));
  experiment::write_file_atomically(dir / experiment::kRunSummaryFileName, summary_text(run, o, timing.summary(), hw));
  return rows;
}

// The live feed of --telemetry: the ring and the head of every sample (nowhere without it).
LiveFeed live_feed(const RtRunOptions& opt, const PreparedRun& run) {
  LiveFeed feed;
  if (opt.telemetry == nullptr) return feed;
  feed.ring = &opt.telemetry->ring();
  feed.head.set_controller(run.name);
  feed.head.samples = static_cast<std::uint32_t>(run.reference.size());
  return feed;
}

void announce_run(const RtRunOptions& opt, const PreparedRun& run) {
  if (opt.telemetry == nullptr) return;
  TelemetryRun t{run.cfg.name, run.name, opt.out.string(), run.cfg.sample_period(), run.reference.size(), {}};
  if (run.table.cartesian) t.tool_reference = run.table.tool_mm;
  opt.telemetry->run_starting(std::move(t));
}

// The run status's end state: finished, stopped (a stop signal), tripped (the supervisor), failed (the card).
void announce_end(const RtRunOptions& opt, const RunOutcome& o, const std::vector<experiment::MetricsRow>& rows) {
  if (opt.telemetry == nullptr) return;
  const TripReason r = o.loop.trip.reason;
  const char* state = !o.loop.trip.active()     ? "finished"
                      : r == TripReason::Signal ? "stopped"
                      : r == TripReason::CardIo ? "failed"
                                                : "tripped";
  const std::string message = o.loop.trip.active() ? describe(o.loop.trip, opt.hw) : "completed";
  opt.telemetry->run_ended(state, message + "; outputs: " + describe(o.outputs, opt.hw), rows);
}

void report(const PreparedRun& run, const RunOutcome& o, const TimingSummary& ts, const RtRunOptions& opt,
            std::ostream& err) {
  if (o.code == kExitOutputNotZero)
    err << "armbench-rt: DANGER: " << describe(o.outputs, opt.hw) << ": the output is not at 0 V, cut the amplifier "
        << "power; exit " << o.code << "\n";
  if (o.loop.trip.active()) {
    err << "armbench-rt: " << describe(o.loop.trip, opt.hw) << "; every D/A set to 0 V; exit " << o.code << "\n";
  } else if (!opt.quiet || o.code != kExitOk) {
    err << "armbench-rt: " << run.cfg.name << "/" << run.name << ": " << o.loop.cycles << " cycles at "
        << run.cfg.control_rate_hz << " Hz; jitter p99 " << ts.jitter.p99 << " us, max " << ts.jitter.max
        << " us; overruns " << ts.overruns << "; exit " << o.code << "\n";
  }
}

}  // namespace

int run_case_on_hardware(const RtRunOptions& opt, const volatile std::sig_atomic_t& stop, std::ostream& err) {
  // ---- everything that can fail on bad input, before the card is touched ----
  PreparedRun run = prepare(opt);
  // The --out policy before anything is created (the staging directory) or the card is opened.
  experiment::check_output_target(opt.out, experiment::OutputKind::rt, opt.force, run.inputs);
  experiment::CycleRecord record;
  record.controller = run.name;
  record.cycle = 1;
  record.cartesian = run.table.cartesian;
  record.reserve(run.reference.size());
  TimingRecorder timing(run.reference.size(), std::llround(run.cfg.sample_period() * 1e9));
  experiment::StagingDir staging(opt.out);  // outputs appear complete or not at all

  // ---- the card: open, start pose, loop, read-back ----
  Pci8136Hardware hw(opt.hw);
  if (const int code = open_card(hw, OpenScope::Full, "armbench-rt: error: ", err)) return code;
  // On an early return the destructor closes the card; nothing was written.
  if (const int code = check_start_pose(hw, opt.hw, run.reference.front(), err)) {
    if (opt.telemetry != nullptr) opt.telemetry->run_ended("failed", "the robot is not at the case's start pose", {});
    return code;
  }
  LiveFeed feed = live_feed(opt, run);
  announce_run(opt, run);
  const RunOutcome outcome = run_on_card(hw, run, opt, timing, record, stop, feed, err);

  // ---- outputs (outside the loop) ----
  const std::vector<experiment::MetricsRow> rows = write_outputs(staging.path(), run, record, timing, outcome, opt.hw);
  write_manifest(staging.path(), run, opt);
  staging.commit();
  announce_end(opt, outcome, rows);
  report(run, outcome, timing.summary(), opt, err);
  return outcome.code;
}

}  // namespace armbench::hw
