// armbench-rt: the hardware target. Runs a case of the simulator (the same YAML, the same
// controller core) on a PCI-8136 in a periodic real-time loop, checks the card (--self-test), or
// sets every output to 0 V (--zero-outputs, the systemd unit's ExecStopPost=). Linked to the vendor
// library or to the virtual card (hw/virtual_pci8136), chosen at link time; --version and
// --self-test name the one linked (pci8136_backend.hpp).
// Exit codes: hw/src/exit_codes.hpp (table in hw/README.md and armbench-rt(1)). Signals: signals.hpp.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "common/config_error.hpp"
#include "exit_codes.hpp"
#include "experiment/output_policy.hpp"
#include "hw_config.hpp"
#include "next_run.hpp"
#include "pci8136_backend.hpp"
#include "rt_overrides.hpp"
#include "rt_run.hpp"
#include "rt_telemetry.hpp"
#include "self_test.hpp"
#include "signals.hpp"
#include "telemetry/exposure.hpp"
#include "zero_outputs.hpp"

#ifndef ARMBENCH_RT_DEFAULT_CONFIG
#define ARMBENCH_RT_DEFAULT_CONFIG "/etc/armbench/rt.yaml"
#endif
#ifndef ARMBENCH_VERSION
#define ARMBENCH_VERSION "unknown"
#endif

namespace {

using namespace armbench::hw;

struct CliOptions {
  std::string config_file = ARMBENCH_RT_DEFAULT_CONFIG;
  std::string case_file, controller, initial_state, out = "rt_out";
  double duration = 0.0, rate = 0.0;
  bool self_test = false, zero_outputs = false, fresh = false, quiet = false, force = false, telemetry = false,
       hold = false;
  TelemetryOptions live;
  std::vector<std::string> sets;  ///< --set KEY=VALUE (rt_overrides.hpp)
  std::vector<std::string> argv;  ///< as given, for manifest.json
};

void add_options(CLI::App& app, CliOptions& o) {
  app.set_version_flag("--version",
                       std::string("armbench-rt " ARMBENCH_VERSION "\ncard backend: ") + pci8136_backend());
  app.add_option("-c,--config", o.config_file, "hardware configuration (wiring, counts, supervisor limits)")
      ->capture_default_str();
  app.add_flag("--self-test", o.self_test, "check the card: read every encoder and input, write 0 V everywhere");
  app.add_flag("--zero-outputs", o.zero_outputs, "write 0 V on every D/A channel, check the read-back, exit");
  app.add_option("case", o.case_file, "case YAML (the simulator's experiments/caseN.yaml)");
  app.add_option("--controller", o.controller, "flc, sofc, sfrbfnc, pid or hfnc (default: the case's first)");
  app.add_option("--initial-state", o.initial_state,
                 "directory with learned_<controller>.txt (default: the case's initial_state_from, as armbench run)");
  app.add_flag("--fresh", o.fresh, "ignore the case's initial_state_from: start from the initial rule table / network");
  app.add_option("-o,--out", o.out,
                 "output directory: new or empty; a previous armbench-rt output only with --force (written atomically)")
      ->capture_default_str();
  app.add_flag("--force", o.force, "replace the previous armbench-rt output at --out (never anything else)");
  app.add_option("--duration", o.duration, "seconds to run: shorter cuts the reference, longer holds its end");
  app.add_option("--rate", o.rate, "control rate in Hz (default: the case's control_rate_hz)");
  app.add_flag("-q,--quiet", o.quiet, "no summary line on success");
  app.add_flag("--telemetry", o.telemetry,
               "stream the loop live (Foxglove WebSocket, the channels of armbench serve) at http://BIND:PORT/");
  app.add_option("--telemetry-port", o.live.port, "TCP port of --telemetry (0: any free one, printed)")
      ->capture_default_str();
  app.add_option("--telemetry-bind", o.live.bind, "address of --telemetry (default 127.0.0.1; any other needs --token)")
      ->capture_default_str();
  app.add_flag(
      "--telemetry-hold", o.hold,
      "after the run keep serving, outputs at 0 V: a client's POST /api/run starts the next (until a stop signal)");
  app.add_option("--token", o.live.token, "secret every telemetry request must carry (Bearer header or ?token=)");
  app.add_option("--set", o.sets,
                 "KEY=VALUE, repeatable: rt.<key> overrides the hardware configuration (rt.start_tolerance, "
                 "rt.axes[2].max_tracking_error), any other key the case (seed, controllers.pid.pid.kp, "
                 "parameters.sofc.gamma); validated like the files, listed in manifest.json")
      ->allow_extra_args(false);
}

// The --telemetry options' usage error, or "": a case run to stream, the bind/token rule.
std::string telemetry_usage_error(const CliOptions& o) {
  if (!o.telemetry)
    return o.hold ? "--telemetry-hold needs --telemetry" : o.live.token.empty() ? "" : "--token needs --telemetry";
  if (o.case_file.empty()) return "--telemetry streams a case run: give a case file";
  return armbench::telemetry::exposure_error(o.live.bind, o.live.token);
}

// A usage error of the options that CLI11 cannot express, or "" when the combination is valid.
std::string usage_error(const CliOptions& o) {
  if (o.self_test && o.zero_outputs) return "--self-test and --zero-outputs exclude each other";
  if ((o.self_test || o.zero_outputs) && !o.case_file.empty())
    return std::string(o.self_test ? "--self-test" : "--zero-outputs") + " takes no case file";
  if (!o.self_test && !o.zero_outputs && o.case_file.empty()) return "a case file is required (or --self-test)";
  if (!o.initial_state.empty() && o.fresh) return "--initial-state and --fresh exclude each other";
  return telemetry_usage_error(o);
}

int dispatch(const CliOptions& o, const CLI::App& app) {
  const armbench::experiment::Overrides overrides = parse_rt_overrides(o.sets);
  const HwConfig hw = load_hw_config(o.config_file, overrides);
  if ((o.self_test || o.zero_outputs) && !case_overrides(overrides).empty())
    throw std::invalid_argument("--set " + case_overrides(overrides).front().key + ": a case key, and " +
                                (o.self_test ? "--self-test" : "--zero-outputs") + " runs no case (only rt.* keys)");
  if (o.zero_outputs) return run_zero_outputs(hw, std::cout, std::cerr);
  if (o.self_test) return run_self_test(hw, std::cout, std::cerr);
  RtRunOptions opt;
  opt.hw = hw;
  opt.case_file = o.case_file;
  opt.controller = o.controller;
  opt.initial_state = o.initial_state;
  opt.fresh = o.fresh;
  opt.out = o.out;
  opt.force = o.force;
  opt.argv = o.argv;
  opt.overrides = overrides;
  if (app.count("--duration") > 0) opt.duration = o.duration;
  if (app.count("--rate") > 0) opt.rate_hz = o.rate;
  opt.quiet = o.quiet;
  if (!o.telemetry) return run_case_on_hardware(opt, stop_requested(), std::cerr);
  RtTelemetry live(o.live);  // its threads start before the loop's thread goes real-time
  std::cout << "armbench-rt: telemetry listening on http://" << o.live.bind << ":" << live.port() << "/" << std::endl;
  opt.telemetry = &live;
  if (!o.hold) return run_case_on_hardware(opt, stop_requested(), std::cerr);
  NextRunGate gate(opt.case_file, opt.out, case_overrides(opt.overrides));
  live.set_gate(&gate);
  const int code = run_case_on_hardware(opt, stop_requested(), std::cerr);
  return hold_for_runs(opt, live, gate, code, stop_requested(), std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  // First: a signal at any later point stops safely (signals.hpp).
  install_signal_handlers();
  CLI::App app{"armbench-rt: the SFRBFNC/SOFC controller core on a PCI-8136 at 200 Hz"};
  CliOptions options;
  add_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  options.argv.assign(argv, argv + argc);
  if (const std::string error = usage_error(options); !error.empty()) {
    std::cerr << "armbench-rt: error: " << error << "\n";
    return kExitBadInput;
  }
  try {
    return dispatch(options, app);
  } catch (const armbench::ConfigError& e) {
    std::cerr << "armbench-rt: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const armbench::experiment::OutputRefused& e) {  // --out: nothing was touched
    std::cerr << "armbench-rt: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "armbench-rt: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "armbench-rt: error: " << e.what() << "\n";
    return kExitInternal;
  }
}
