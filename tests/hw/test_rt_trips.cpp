// armbench-rt against the virtual card, one process per test: every supervisor trip injected
// through the card ends with 0 V on every D/A channel in the cycle the trip is seen, and the
// documented exit code; bad input gives a clear error and no voltage at all; --self-test, --version.
// (Signals, crashes, kill -9 and stuck outputs: test_rt_safe_stop.cpp.)
//
// "Within one period" is checked by cycle, not by wall clock: after the card first shows the
// fault (the log's fault:<kind> line is written by the I/O call that first sees it), the very next
// D/A writes are the six 0 V writes, with no controller write in between. The measured latencies
// are printed (and reported in hw/README.md), never asserted against a time bound.
#include <gtest/gtest.h>

#include "../../hw/src/exit_codes.hpp"
#include "rt_process.hpp"

namespace armbench::hw::testing {
namespace {

// Checks the safe stop: the writes that follow the first sight of the fault (or, for faults the
// supervisor sees only through their effect, the last controller write) are 0 V on every channel,
// and nothing but 0 V is written afterwards.
void expect_safe_stop(const RtRun& r, const std::string& fault_event, bool immediate) {
  ASSERT_FALSE(r.log.empty()) << r.output;
  std::size_t seen = r.log.size();
  for (std::size_t i = 0; i < r.log.size(); ++i)
    if (r.log[i].event == fault_event) {
      seen = i;
      break;
    }
  ASSERT_LT(seen, r.log.size()) << "the fault never became active:\n" << r.output;
  std::size_t first_write_after = seen + 1;
  while (first_write_after < r.log.size() && r.log[first_write_after].event != "write") ++first_write_after;
  const std::size_t block = zero_block(r.log, immediate ? first_write_after : seen);
  ASSERT_LT(block, r.log.size()) << "no 0 V on every channel after the fault:\n" << r.output;
  if (immediate) {
    EXPECT_EQ(block, first_write_after) << "a controller write came between the fault and 0 V";
  }
  for (std::size_t i = block; i < r.log.size(); ++i)
    if (r.log[i].event == "write") {
      EXPECT_EQ(r.log[i].requested, 0.0) << "non-zero write after the stop";
    }
  // The last controller write before the zero block, for the latency report.
  double last_command_t = r.log[seen].t;
  for (std::size_t i = block; i-- > 0;)
    if (r.log[i].event == "write" && r.log[i].requested != 0.0) {
      last_command_t = r.log[i].t;
      break;
    }
  std::printf(
      "[ latency ] %s: fault seen at %.6f s, 0 V on all channels at %.6f s (%.3f ms after the sight, "
      "%.3f ms after the last command)\n",
      fault_event.c_str(), r.log[seen].t, r.log[block + 5].t, (r.log[block + 5].t - r.log[seen].t) * 1e3,
      (r.log[block + 5].t - last_command_t) * 1e3);
}

TEST(RtTrips, LimitSwitch) {
  const RtRun r = run_rt("limit", "faults: [{kind: limit_switch, t: 0.4, axis: 1, side: plus}]\n",
                         case2_args(scratch("limit_out") / "out", 1.5));
  EXPECT_EQ(r.code, kExitLimitSwitch) << r.output;
  EXPECT_NE(r.output.find("end-limit switch"), std::string::npos) << r.output;
  expect_safe_stop(r, "fault:limit_switch", true);
}

TEST(RtTrips, AlarmInput) {
  const RtRun r = run_rt("alarm", "faults: [{kind: alarm, t: 0.4}]\n", case2_args(scratch("alarm_out") / "out", 1.5));
  EXPECT_EQ(r.code, kExitAlarm) << r.output;
  expect_safe_stop(r, "fault:alarm", true);
}

TEST(RtTrips, EncoderJump) {
  // 20000 counts on J2 is about 40 degrees in one read (480 counts per degree).
  const RtRun r = run_rt("jump", "faults: [{kind: encoder_jump, t: 0.4, axis: 1, counts: 20000}]\n",
                         case2_args(scratch("jump_out") / "out", 1.5));
  EXPECT_EQ(r.code, kExitEncoderJump) << r.output;
  expect_safe_stop(r, "fault:encoder_jump", true);
}

TEST(RtTrips, ACounterWrapIsNotAJump) {
  // A change of exactly 2^32 counts leaves the 32-bit counter where it was: the seam's unwrapping
  // sees no motion, so the run completes (the same jump plus 20000 counts is the trip above).
  const RtRun r = run_rt("wrap", "faults: [{kind: encoder_jump, t: 0.3, axis: 1, counts: 4294967296}]\n",
                         case2_args(scratch("wrap_out") / "out", 1.0));
  EXPECT_EQ(r.code, kExitOk) << r.output;
  bool seen = false;
  for (const LogEntry& e : r.log) seen = seen || e.event == "fault:encoder_jump";
  EXPECT_TRUE(seen) << "the injected wrap never became active";
}

TEST(RtTrips, StuckOutputTripsAndIsReportedAsNotAtZero) {
  // J6's amplifier input stuck at +8 V: the wrist roll runs away until the tracking error trips;
  // the 0 V written then does not reach the output, and the read-back says so (exit 18, not 13).
  const fs::path out = scratch("stuck_out") / "out";
  const RtRun r =
      run_rt("stuck", "faults: [{kind: stuck_output, t: 0.3, channel: 5, volts: 8.0}]\n", case2_args(out, 3.0),
             kShippedConfig);  // the shipped tracking trip is what stops the runaway
  EXPECT_EQ(r.code, kExitOutputNotZero) << r.output;
  EXPECT_NE(r.output.find("tracking error too large (axis J6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("D/A channel 5 (J6) reads 7.998 V after 0 V was written"), std::string::npos) << r.output;
  expect_safe_stop(r, "fault:stuck_output", false);
  const std::string run = slurp(out / "run.txt");
  EXPECT_NE(run.find("outputs_after_stop: D/A channel 5 (J6) reads 7.998 V"), std::string::npos) << run;
  EXPECT_NE(run.find("exit_code: 18"), std::string::npos) << run;
}

TEST(RtTrips, OverrunWatchdog) {
  // Every cycle's digital-input read takes 12 ms from t = 0.4 s: each cycle misses its deadline.
  const fs::path out = scratch("overrun_out") / "out";
  const RtRun r = run_rt("overrun", "faults: [{kind: delay, t: 0.4, seconds: 0.012}]\n", case2_args(out, 2.0),
                         kShippedConfig);  // the shipped watchdog: 5 in a row
  EXPECT_EQ(r.code, kExitOverrun) << r.output;
  expect_safe_stop(r, "fault:delay", false);
  const std::string run = slurp(out / "run.txt");
  EXPECT_NE(run.find("overrun watchdog"), std::string::npos) << run;
}

TEST(RtTrips, SoftLimit) {
  // A config whose J1 soft limit sits 5 mm past the start: Case 2 drives J1 from -430 to +200 mm.
  const fs::path dir = scratch("soft_cfg");
  std::string cfg = stall_tolerant_config_text();
  const std::string from = "soft_lower: -495, soft_upper: 495";
  ASSERT_NE(cfg.find(from), std::string::npos);
  cfg.replace(cfg.find(from), from.size(), "soft_lower: -495, soft_upper: -425");
  std::ofstream(dir / "rt.yaml") << cfg;
  const RtRun r = run_rt("soft", "", case2_args(scratch("soft_out") / "out", 2.5), (dir / "rt.yaml").string());
  EXPECT_EQ(r.code, kExitSoftLimit) << r.output;
  EXPECT_NE(r.output.find("soft joint limit (axis J1"), std::string::npos) << r.output;
  ASSERT_FALSE(r.log.empty());
  const std::size_t block = zero_block(r.log, 0);
  ASSERT_LT(block, r.log.size());
  for (std::size_t i = block; i < r.log.size(); ++i)
    if (r.log[i].event == "write") {
      EXPECT_EQ(r.log[i].requested, 0.0);
    }
}

// ---- bad input: a clear error, the documented code, and not a single voltage written ----

TEST(RtBadInput, NoCardPresent) {
  const RtRun r = run_rt("nocard", "cards: 0\n", case2_args(scratch("nocard_out") / "out", 1.0));
  EXPECT_EQ(r.code, kExitNoCard) << r.output;
  EXPECT_NE(r.output.find("no PCI-8136 card found"), std::string::npos) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
  EXPECT_FALSE(fs::exists(scratch("nocard_out") / "out")) << "no half-written output directory";
}

TEST(RtBadInput, InitialisationErrorCodes) {
  RtRun r = run_rt("initerr", "initial_error: 8\n", case2_args(scratch("initerr_out") / "out", 1.0));
  EXPECT_EQ(r.code, kExitCardInit) << r.output;
  EXPECT_NE(r.output.find("ERR_PCIBiosNotExist (8)"), std::string::npos) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
  r = run_rt("aerr", "a_initial_error: 24\n", case2_args(scratch("aerr_out") / "out", 1.0));
  EXPECT_EQ(r.code, kExitCardInit) << r.output;
  EXPECT_NE(r.output.find("_8136_A_Initial failed: ERR_DeviceIoFail (24)"), std::string::npos) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
  r = run_rt("perr", "p_initial_error: 1\n", "--self-test");
  EXPECT_EQ(r.code, kExitCardInit) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
}

TEST(RtBadInput, MoreAxesThanTheCardHas) {
  const fs::path dir = scratch("axes7_cfg");
  std::string cfg = slurp(ARMBENCH_SOURCE_DIR "/hw/config/rt.yaml");
  const std::string models = "actuators: ../../models/";
  cfg.replace(cfg.find(models), models.size(), "actuators: " ARMBENCH_SOURCE_DIR "/models/");
  cfg +=
      "  - {name: J7, encoder: 6, dac: 6, counts_per_unit: 100, soft_lower: -1, soft_upper: 1, "
      "max_tracking_error: 1, max_speed: 1}\n";
  std::ofstream(dir / "rt.yaml") << cfg;
  const RtRun r = run_rt("axes7", "", case2_args(scratch("axes7_out") / "out", 1.0), (dir / "rt.yaml").string());
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("7 axes, the PCI-8136 has 6 D/A channels"), std::string::npos) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
}

TEST(RtBadInput, RobotNotAtTheStartPose) {
  const RtRun r = run_rt("startpose", "",
                         "'" ARMBENCH_SOURCE_DIR "/experiments/case3.yaml' --controller pid --fresh --out '" +
                             (scratch("startpose_out") / "out").string() + "'");
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("move the robot to the start pose"), std::string::npos) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
}

TEST(RtBadInput, BadFilesAndArguments) {
  const fs::path dir = scratch("badfiles");
  std::ofstream(dir / "bad.yaml") << "card: 0\naxes: []\nbogus: 1\n";
  RtRun r = run_rt("badcfg", "", case2_args(dir / "out", 1.0), (dir / "bad.yaml").string());
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("bogus"), std::string::npos) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
  std::string missing = "'";
  missing.append((dir / "missing_case.yaml").string()).append("' --out '").append((dir / "o").string()).append("'");
  r = run_rt("badcase", "", missing);
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("missing_case.yaml"), std::string::npos) << r.output;
  r = run_rt("badctl", "",
             "'" ARMBENCH_SOURCE_DIR "/experiments/case2.yaml' --controller nosuch --fresh --out '" +
                 (dir / "o").string() + "'");
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("nosuch"), std::string::npos) << r.output;
  r = run_rt("nostate", "",
             "'" ARMBENCH_SOURCE_DIR "/experiments/case2.yaml' --controller sofc --out '" + (dir / "o").string() + "'");
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("learned_sofc"), std::string::npos) << r.output;
  EXPECT_EQ(count_writes(r.log), 0u);
}

// --out follows armbench's policy (experiment/output_policy.hpp, issue 12): a user's directory, a
// file or a device is refused before the card is touched and left as it was; a previous
// armbench-rt output is replaced only with --force.
TEST(RtBadInput, OutFollowsTheOutPolicy) {
  const fs::path dir = scratch("out_policy");
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "notes.txt") << "a user's file\n";
  RtRun r = run_rt("out_mine", "", case2_args(dir / "mine", 0.2));
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("not an armbench output"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "mine" / "notes.txt"));
  EXPECT_EQ(count_writes(r.log), 0u);
  std::ofstream(dir / "file") << "x";
  r = run_rt("out_file", "", case2_args(dir / "file", 0.2));
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("is an existing file"), std::string::npos) << r.output;
  r = run_rt("out_dev", "", case2_args("/dev/null", 0.2));
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("device, FIFO or socket"), std::string::npos) << r.output;
  // A run, then the same --out again: refused without --force, replaced with it.
  r = run_rt("out_first", "", case2_args(dir / "rt", 0.2));
  ASSERT_EQ(r.code, kExitOk) << r.output;
  EXPECT_NE(slurp((dir / "rt" / "manifest.json").string()).find("\"armbench_output\": \"rt\""), std::string::npos);
  r = run_rt("out_again", "", case2_args(dir / "rt", 0.2));
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("pass --force"), std::string::npos) << r.output;
  r = run_rt("out_force", "", case2_args(dir / "rt", 0.2) + " --force");
  EXPECT_EQ(r.code, kExitOk) << r.output;
}

// --set (hw/src/rt_overrides.hpp): rt.* edits the hardware configuration as the file would, every
// other key the case; both are listed in manifest.json; a bad one is refused before the card is
// touched, naming the override.
TEST(RtOverrides, SetEditsTheHardwareConfigAndTheCase) {
  const fs::path dir = scratch("set_rt");
  // The soft-limit trip of RtTrips.SoftLimit, from the shipped config and one override.
  RtRun r = run_rt("set_soft", "", case2_args(dir / "soft", 2.5) + " --set 'rt.axes[0].soft_upper=-425'");
  EXPECT_EQ(r.code, kExitSoftLimit) << r.output;
  EXPECT_NE(r.output.find("soft joint limit (axis J1"), std::string::npos) << r.output;
  r = run_rt("set_ok", "", case2_args(dir / "ok", 0.2) + " --set rt.start_tolerance=2 --set seed=5");
  ASSERT_EQ(r.code, kExitOk) << r.output;
  const std::string manifest = slurp((dir / "ok" / "manifest.json").string());
  EXPECT_NE(manifest.find("\"overrides\": [\n    \"rt.start_tolerance=2\",\n    \"seed=5\"\n  ]"), std::string::npos)
      << manifest;
  EXPECT_NE(manifest.find("\"seed\": 5"), std::string::npos) << manifest;
  const std::pair<const char*, const char*> bad[] = {
      {"'rt.axes[1].max_speed=-1'", "--set: field 'rt.axes[1].max_speed' = '-1': must be positive"},
      {"rt.start_tolernce=2", "--set: field 'rt.start_tolernce' = '2': unknown key"},
      {"plant.friction=false", "a parameter of the simulated plant"},
      {"controllers.pid.pid.kp=nan", "--set: field 'controllers.pid.pid.kp' = 'nan'"},
      {"seed", "expected KEY=VALUE"}};
  for (const auto& [set, message] : bad) {
    r = run_rt("set_bad", "", case2_args(dir / "bad", 0.2) + " --set " + set);
    EXPECT_EQ(r.code, kExitBadInput) << set << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << set << ": " << r.output;
    EXPECT_EQ(count_writes(r.log), 0u) << set;
    EXPECT_FALSE(fs::exists(dir / "bad")) << set;
  }
  r = run_rt("set_selftest", "", "--self-test --set seed=5");
  EXPECT_EQ(r.code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("runs no case"), std::string::npos) << r.output;
}

TEST(RtSelfTest, ReadsEveryEncoderAndWritesZeroEverywhere) {
  const RtRun r = run_rt("selftest", "", "--self-test");
  EXPECT_EQ(r.code, kExitOk) << r.output;
  EXPECT_NE(r.output.find("self-test: PASS"), std::string::npos) << r.output;
  for (const char* j : {"J1 ", "J2 ", "J3 ", "J4 ", "J5 ", "J6 "}) {
    EXPECT_NE(r.output.find(j), std::string::npos);
  }
  ASSERT_GE(count_writes(r.log), 6u);
  for (const LogEntry& e : r.log)
    if (e.event == "write") {
      EXPECT_EQ(e.requested, 0.0);
    }
  EXPECT_LT(zero_block(r.log, 0), r.log.size());
}

TEST(RtSelfTest, NamesTheCardBackend) {
  RtRun r = run_rt("version", "", "--version");
  EXPECT_EQ(r.code, kExitOk) << r.output;
  EXPECT_NE(r.output.find("card backend: virtual PCI-8136"), std::string::npos) << r.output;
  r = run_rt("selftest_backend", "", "--self-test");
  EXPECT_NE(r.output.find("self-test: card backend: virtual PCI-8136"), std::string::npos) << r.output;
}

TEST(RtSelfTest, FailsWhenAnOutputIsStuck) {
  const RtRun r =
      run_rt("selftest_stuck", "faults: [{kind: stuck_output, t: 0, channel: 2, volts: -3.0}]\n", "--self-test");
  EXPECT_EQ(r.code, kExitOutputNotZero) << r.output;
  EXPECT_NE(r.output.find("D/A channel 2 (J3) reads -2.998 V"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("self-test: FAIL"), std::string::npos) << r.output;
}

TEST(RtSelfTest, FailsWhenTheAlarmIsActive) {
  const RtRun r = run_rt("selftest_alarm", "faults: [{kind: alarm, t: 0}]\n", "--self-test");
  EXPECT_EQ(r.code, kExitSelfTestFailed) << r.output;
  EXPECT_NE(r.output.find("alarm input is active"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace armbench::hw::testing
