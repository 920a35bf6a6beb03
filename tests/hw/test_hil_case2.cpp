// Hardware-in-the-loop: armbench-rt on the virtual card runs Case 2 in real time (5 s) from the
// learned-state file Case 1 left (found through the case's initial_state_from, as the simulator
// does), and its tracking metrics agree with the simulator runner's (`armbench run`) for the same
// case, controller and learned state: the proof that the controller core, the case file and the
// metrics are the same on both sides.
//
// Controller: kController (PID). At the time of writing the learning controllers of the core did
// not yet track Case 2 (SFRBFNC: 113 mm max J1 error in the simulator itself), which trips the
// 25 mm tracking-error supervisor on the card; the comparison is about the same core giving the
// same numbers, so it uses the controller that tracks. Switch kController to "sfrbfnc" once it does.
//
// Why they are not identical: the simulator samples the plant at exactly k * 5 ms and holds each
// command for exactly 5 ms; on the virtual card the loop wakes with the machine's timing jitter,
// the plant is advanced to the wall clock in whole 0.5 ms physics steps, a command reaches the
// plant the execution time after its read, and the robot rests under gravity at 0 V for the few
// milliseconds between the card's power-up and the first cycle. Tolerance (kRelTol, kAbsTol):
// each channel's max and RMS error agree within 10 % of the simulator's value plus an absolute
// floor of 0.02 mm / 0.02 deg (8 counts on J1, 4 on J6, the coarsest axis). Measured on this
// machine (loaded by parallel builds): within 1 % on every channel (PID; J1 max 1.5675 vs 1.5600
// mm, RMS 0.7135 vs 0.7139 mm). A different controller (FLC, simulator) is far outside it.
// A run in which the VM stalled the loop past a period is not that experiment (one 11.8 ms stall in
// a CI run made J1's max error 2.74 mm against the simulator's 1.57): it is made again
// (kRealTimeAttempts, hil_support.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

#include "experiment/metrics.hpp"
#include "hil_support.hpp"

namespace armbench::hw::testing {
namespace {

constexpr double kRelTol = 0.10;
constexpr double kAbsTol = 0.02;
const std::string kController = "pid";
const std::string kOther = "flc";
const char* kCase2Start = "[-430.0, 60.83, 57.84, -1.55, -56.28, 0.0]";

struct Runs {
  fs::path root;
  std::vector<experiment::MetricsRow> sim, hil;
  std::string log;
};

// The scratch directory of this process, once runs() has made it.
fs::path g_scratch_root;

// Removes this process's pid-named scratch directory after its tests, when they all passed (a
// failure keeps it to look at); without this, one directory per test process piles up.
class RemoveScratchWhenPassed : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!g_scratch_root.empty() && ::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(g_scratch_root);
  }
};
[[maybe_unused]] ::testing::Environment* const kRemoveScratch =
    ::testing::AddGlobalTestEnvironment(new RemoveScratchWhenPassed);  // gtest owns it

const Runs& runs() {
  static Runs r = [] {
    Runs out;
    // One directory per test process: ctest -j runs the tests of this file in parallel.
    out.root = scratch("hil_case2_" + std::to_string(getpid()));
    g_scratch_root = out.root;
    const std::string quiet = " --quiet --no-render --jobs 1";
    const fs::path o = out.root / "output.txt";
    int code = run_command("",
                           std::string("'") + ARMBENCH_EXE +
                               "' run '" ARMBENCH_SOURCE_DIR "/experiments/case1.yaml' --controllers " + kController +
                               "," + kOther + " --cycles 2 --out '" + (out.root / "case1").string() + "'" + quiet,
                           o);
    out.log += "case1 sim: exit " + std::to_string(code) + "\n" + slurp(o);
    if (code != 0) return out;
    code = run_command("",
                       std::string("'") + ARMBENCH_EXE +
                           "' run '" ARMBENCH_SOURCE_DIR "/experiments/case2.yaml' --controllers " + kController + "," +
                           kOther + " --out '" + (out.root / "case2_sim").string() + "'" + quiet,
                       o);
    out.log += "case2 sim: exit " + std::to_string(code) + "\n" + slurp(o);
    if (code != 0) return out;
    out.sim = experiment::read_metrics_csv(out.root / "case2_sim" / "metrics.csv");
    std::ofstream(out.root / "card.yaml") << "urdf: " ARMBENCH_SOURCE_DIR "/models/rvm1_slide.urdf\n"
                                          << "actuators: " ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml\n"
                                          << "initial_position: " << kCase2Start << "\n";
    const std::string env = "ARMBENCH_VPCI8136_CONFIG='" + (out.root / "card.yaml").string() + "'";
    // The shipped rt.yaml, except the overrun watchdog: this shared machine has no RT kernel and
    // stalls for tens of milliseconds now and then (hw/README.md), which would trip the shipped
    // 5-overrun watchdog and end the comparison early. The watchdog has its own trip test.
    {
      std::ifstream in(ARMBENCH_SOURCE_DIR "/hw/config/rt.yaml");
      std::ofstream cfg(out.root / "rt_hil.yaml");
      for (std::string line; std::getline(in, line);) {
        if (line.rfind("max_consecutive_overruns:", 0) == 0) line = "max_consecutive_overruns: 100";
        if (line.rfind("actuators: ../../models/", 0) == 0)
          line = "actuators: " ARMBENCH_SOURCE_DIR "/models/" + line.substr(24);
        cfg << line << "\n";
      }
    }
    const std::string rt = std::string("'") + ARMBENCH_RT_EXE + "' --config '" + (out.root / "rt_hil.yaml").string() +
                           "' '" ARMBENCH_SOURCE_DIR "/experiments/case2.yaml' --controller " + kController;
    // The same learned-state lookup as the simulator: case1/ next to the output directory. A run
    // that overran a period is made again (kRealTimeAttempts, hil_support.hpp); when every run
    // overran, out.hil stays empty and the tests fail with this log.
    const fs::path hil = out.root / "case2_hil";
    const RealTimeRun run = run_until_no_overrun(env, rt + " --out '" + hil.string() + "'", hil, o);
    out.log += "case2 hil:\n" + run.log;
    if (!run.ok) return out;
    out.hil = experiment::read_metrics_csv(out.root / "case2_hil" / "metrics.csv");
    return out;
  }();
  return r;
}

bool within(double hil, double sim) { return std::abs(hil - sim) <= kRelTol * std::abs(sim) + kAbsTol; }

const std::vector<std::string> kChannels = {"J1", "J2", "J3", "J4", "J5", "X", "Y", "Z"};

TEST(HilCase2, RunsInRealTimeOnTheVirtualCard) {
  const Runs& r = runs();
  ASSERT_FALSE(r.hil.empty()) << r.log;
  const std::string run = slurp(r.root / "case2_hil" / "run.txt");
  EXPECT_NE(run.find("cycles: 1001 of 1001"), std::string::npos) << run;  // 5 s at 200 Hz, k = 0..1000
  EXPECT_NE(run.find("outcome: completed"), std::string::npos) << run;
  EXPECT_NE(run.find("learned_" + kController + ".txt"), std::string::npos) << "it must start from Case 1's state:\n"
                                                                            << run;
}

TEST(HilCase2, TrackingMetricsAgreeWithTheSimulatorRunner) {
  const Runs& r = runs();
  ASSERT_FALSE(r.sim.empty()) << r.log;
  ASSERT_FALSE(r.hil.empty()) << r.log;
  for (const std::string& ch : kChannels) {
    const experiment::MetricsRow* s = experiment::find_metric(r.sim, kController, 1, ch);
    const experiment::MetricsRow* h = experiment::find_metric(r.hil, kController, 1, ch);
    ASSERT_NE(s, nullptr) << ch;
    ASSERT_NE(h, nullptr) << ch;
    std::printf("[ compare ] %-2s max %.4f (sim) %.4f (hil)   rms %.4f (sim) %.4f (hil)\n", ch.c_str(),
                s->max_abs_error, h->max_abs_error, s->rms_error, h->rms_error);
    EXPECT_TRUE(within(h->max_abs_error, s->max_abs_error))
        << ch << " max: hil " << h->max_abs_error << " sim " << s->max_abs_error;
    EXPECT_TRUE(within(h->rms_error, s->rms_error)) << ch << " rms: hil " << h->rms_error << " sim " << s->rms_error;
  }
}

TEST(HilCase2, TheToleranceSeparatesADifferentController) {
  const Runs& r = runs();
  ASSERT_FALSE(r.hil.empty()) << r.log;
  int outside = 0;
  for (const std::string& ch : kChannels) {
    const experiment::MetricsRow* other = experiment::find_metric(r.sim, kOther, 1, ch);
    const experiment::MetricsRow* h = experiment::find_metric(r.hil, kController, 1, ch);
    ASSERT_NE(other, nullptr) << ch;
    ASSERT_NE(h, nullptr) << ch;
    outside += !within(h->max_abs_error, other->max_abs_error) || !within(h->rms_error, other->rms_error);
  }
  EXPECT_GT(outside, 0) << "the comparison would not notice a different controller";
}

}  // namespace
}  // namespace armbench::hw::testing
