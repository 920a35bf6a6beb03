#pragma once
// One hardware run of a case: what armbench-rt does without --self-test.
//
// Inputs : RtRunOptions: the hardware config, the case YAML (the simulator's own file, read by
//          armbench_case), the controller name, the learned state (a directory as
//          `armbench run --initial-state`, the case's initial_state_from, or none with --fresh), the output directory,
//          an optional duration (shorter: the reference is cut; longer: its last sample is held) and rate override.
// Order  : everything that can fail on bad input (config, case, reference, controller, learned
//          state, buffers) is done BEFORE the card is opened; then open, start-pose check (the
//          robot must rest at the reference's first sample), real-time setup, the loop (0 V on
//          every channel when it ends, however it ends), the read-back of the outputs, close.
// Outputs: in `out` (written atomically, also after a trip): metrics.csv (the simulator's schema),
//          timing.csv (period, |period - nominal|, wake-up latency, execution: mean, std, min,
//          max, p99, overruns), timing_cycles.csv, timeseries_<controller>_c1.csv,
//          learned_<controller>.txt, run.txt (outcome, trip reason, read-back, real-time status),
//          manifest.json ("armbench_output": "rt": what the --out policy recognises; inputs' SHA-256,
//          argv). `out` follows armbench's --out policy, checked before the card is opened: a
//          previous armbench-rt output is replaced only with `force`, anything else that exists
//          (a user's directory, a file, a device, an input's directory) is refused (exit 2).
//          Returns the exit code (exit_codes.hpp; 18 when an output did not go to 0 V).
// Telemetry: with `telemetry` set (armbench-rt --telemetry) the loop pushes every cycle's sample
//          into its ring; the run is announced once the card is open and the start pose checked,
//          and ended (state, message, the metrics rows) once every output is back at 0 V.
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "experiment/overrides.hpp"
#include "hw_config.hpp"

namespace armbench::hw {

class RtTelemetry;

struct RtRunOptions {
  HwConfig hw;
  std::filesystem::path case_file;
  std::string controller;                ///< empty: the case's first controller
  std::filesystem::path initial_state;   ///< directory with learned_<controller>.txt; empty: the
                                         ///< case's initial_state_from (resolved as `armbench run` does)
  bool fresh = false;                    ///< ignore initial_state_from: start from the initial state
  std::filesystem::path out = "rt_out";  ///< the --out policy of armbench (experiment/output_policy.hpp)
  bool force = false;                    ///< replace a previous armbench-rt output at `out`
  std::vector<std::string> argv;         ///< the program's argv, for manifest.json
  experiment::Overrides overrides;       ///< --set (rt.* already in `hw`), then a held run's edits
  std::optional<double> duration;        ///< s
  std::optional<double> rate_hz;
  bool quiet = false;
  RtTelemetry* telemetry = nullptr;  ///< the live stream, or none
};

int run_case_on_hardware(const RtRunOptions& options, const volatile std::sig_atomic_t& stop, std::ostream& err);

}  // namespace armbench::hw
