// armbench-rt: the hardware target. Runs a case of the simulator (the same YAML, the same
// controller core) on a PCI-8136 in a periodic real-time loop, or checks the card (--self-test).
// Linked to the vendor library or to the virtual card (hw/virtual_pci8136): it cannot tell which.
// Exit codes: hw/src/exit_codes.hpp (table in hw/README.md).
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>

#include "common/config_error.hpp"
#include "exit_codes.hpp"
#include "hw_config.hpp"
#include "rt_run.hpp"
#include "self_test.hpp"

#ifndef ARMBENCH_RT_DEFAULT_CONFIG
#define ARMBENCH_RT_DEFAULT_CONFIG "/etc/armbench/rt.yaml"
#endif

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int) { g_stop = 1; }

void install_stop_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: clock_nanosleep returns EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace armbench::hw;
  CLI::App app{"armbench-rt: the SFRBFNC/SOFC controller core on a PCI-8136 at 200 Hz"};
  app.set_version_flag("--version", std::string("armbench-rt 0.1.0"));
  std::string config_file = ARMBENCH_RT_DEFAULT_CONFIG;
  std::string case_file, controller, initial_state, out = "rt_out";
  double duration = 0.0, rate = 0.0;
  bool self_test = false, fresh = false, quiet = false;
  app.add_option("-c,--config", config_file, "hardware configuration (wiring, counts, supervisor limits)")
      ->capture_default_str();
  app.add_flag("--self-test", self_test, "check the card: read every encoder and input, write 0 V everywhere");
  app.add_option("case", case_file, "case YAML (the simulator's experiments/caseN.yaml)");
  app.add_option("--controller", controller, "flc, sofc, sfrbfnc, pid or hfnc (default: the case's first)");
  app.add_option("--initial-state", initial_state,
                 "directory with learned_<controller>.txt (default: the case's initial_state_from, as armbench run)");
  app.add_flag("--fresh", fresh, "ignore the case's initial_state_from: start from the initial rule table / network");
  app.add_option("-o,--out", out, "output directory (replaced atomically)")->capture_default_str();
  app.add_option("--duration", duration, "seconds to run: shorter cuts the reference, longer holds its end");
  app.add_option("--rate", rate, "control rate in Hz (default: the case's control_rate_hz)");
  app.add_flag("-q,--quiet", quiet, "no summary line on success");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  install_stop_handlers();
  try {
    const HwConfig hw = load_hw_config(config_file);
    if (self_test) return run_self_test(hw, std::cout, std::cerr);
    if (case_file.empty()) {
      std::cerr << "armbench-rt: error: a case file is required (or --self-test)\n";
      return kExitBadInput;
    }
    if (!initial_state.empty() && fresh) {
      std::cerr << "armbench-rt: error: --initial-state and --fresh exclude each other\n";
      return kExitBadInput;
    }
    RtRunOptions opt;
    opt.hw = hw;
    opt.case_file = case_file;
    opt.controller = controller;
    opt.initial_state = initial_state;
    opt.fresh = fresh;
    opt.out = out;
    if (app.count("--duration") > 0) opt.duration = duration;
    if (app.count("--rate") > 0) opt.rate_hz = rate;
    opt.quiet = quiet;
    return run_case_on_hardware(opt, g_stop, std::cerr);
  } catch (const armbench::ConfigError& e) {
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
