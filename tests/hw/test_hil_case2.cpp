// Hardware-in-the-loop: armbench-rt on the virtual card runs Case 2 in real time (5 s) from the
// state SFRBFNC learned in Case 1, and its tracking metrics agree with the simulator runner's
// (`armbench run`) for the same case, controller and learned state: the proof that the controller
// core, the case file and the metrics are the same on both sides.
//
// Why they are not identical: the simulator samples the plant at exactly k * 5 ms and holds each
// command for exactly 5 ms; on the virtual card the loop wakes with the machine's timing jitter,
// the plant is advanced to the wall clock in whole 0.5 ms physics steps, a command reaches the
// plant the execution time after its read, and the robot rests under gravity at 0 V for the few
// milliseconds between the card's power-up and the first cycle. Tolerance (kRelTol, kAbsTol):
// each channel's max and RMS error agree within 50 % of the simulator's value plus an absolute
// floor of 2 encoder counts' worth (0.02 mm / 0.02 deg) — far tighter than what a different
// controller, gain or learned state gives (the test also shows that: the fresh, unlearned
// controller is outside the same tolerance on at least one channel).
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/metrics.hpp"
#include "hil_support.hpp"

namespace armbench::hw::testing {
namespace {

constexpr double kRelTol = 0.5;
constexpr double kAbsTol = 0.02;
const char* kCase2Start = "[-430.0, 60.83, 57.84, -1.55, -56.28, 0.0]";

struct Runs {
  fs::path root;
  std::vector<experiment::MetricsRow> sim, hil, hil_fresh;
  std::string log;
};

const Runs& runs() {
  static Runs r = [] {
    Runs out;
    out.root = scratch("hil_case2");
    const std::string quiet = " --quiet --no-render --jobs 1";
    const fs::path o = out.root / "output.txt";
    int code = run_command("", std::string("'") + ARMBENCH_EXE + "' run '" ARMBENCH_SOURCE_DIR
                                   "/experiments/case1.yaml' --controllers sfrbfnc --cycles 2 --out '" +
                                   (out.root / "case1").string() + "'" + quiet,
                           o);
    out.log += "case1 sim: exit " + std::to_string(code) + "\n" + slurp(o);
    if (code != 0) return out;
    code = run_command("", std::string("'") + ARMBENCH_EXE + "' run '" ARMBENCH_SOURCE_DIR
                               "/experiments/case2.yaml' --controllers sfrbfnc --out '" +
                               (out.root / "case2_sim").string() + "'" + quiet,
                       o);
    out.log += "case2 sim: exit " + std::to_string(code) + "\n" + slurp(o);
    if (code != 0) return out;
    out.sim = experiment::read_metrics_csv(out.root / "case2_sim" / "metrics.csv");
    std::ofstream(out.root / "card.yaml") << "urdf: " ARMBENCH_SOURCE_DIR "/models/rvm1_slide.urdf\n"
                                          << "actuators: " ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml\n"
                                          << "initial_position: " << kCase2Start << "\n";
    const std::string env = "ARMBENCH_VPCI8136_CONFIG='" + (out.root / "card.yaml").string() + "'";
    const std::string rt = std::string("'") + ARMBENCH_RT_EXE + "' --config '" ARMBENCH_SOURCE_DIR
                           "/hw/config/rt.yaml' '" ARMBENCH_SOURCE_DIR "/experiments/case2.yaml' --controller sfrbfnc";
    // The same learned-state lookup as the simulator: case1/ next to the output directory.
    code = run_command(env, rt + " --out '" + (out.root / "case2_hil").string() + "'", o);
    out.log += "case2 hil: exit " + std::to_string(code) + "\n" + slurp(o);
    if (code != 0) return out;
    out.hil = experiment::read_metrics_csv(out.root / "case2_hil" / "metrics.csv");
    code = run_command(env, rt + " --fresh --out '" + (out.root / "case2_hil_fresh").string() + "'", o);
    out.log += "case2 hil fresh: exit " + std::to_string(code) + "\n" + slurp(o);
    if (code == 0) out.hil_fresh = experiment::read_metrics_csv(out.root / "case2_hil_fresh" / "metrics.csv");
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
  EXPECT_NE(run.find("learned_sfrbfnc.txt"), std::string::npos) << "it must start from Case 1's state:\n" << run;
}

TEST(HilCase2, TrackingMetricsAgreeWithTheSimulatorRunner) {
  const Runs& r = runs();
  ASSERT_FALSE(r.sim.empty()) << r.log;
  ASSERT_FALSE(r.hil.empty()) << r.log;
  for (const std::string& ch : kChannels) {
    const experiment::MetricsRow* s = experiment::find_metric(r.sim, "sfrbfnc", 1, ch);
    const experiment::MetricsRow* h = experiment::find_metric(r.hil, "sfrbfnc", 1, ch);
    ASSERT_NE(s, nullptr) << ch;
    ASSERT_NE(h, nullptr) << ch;
    std::printf("[ compare ] %-2s max %.4f (sim) %.4f (hil)   rms %.4f (sim) %.4f (hil)\n", ch.c_str(),
                s->max_abs_error, h->max_abs_error, s->rms_error, h->rms_error);
    EXPECT_TRUE(within(h->max_abs_error, s->max_abs_error)) << ch << " max: hil " << h->max_abs_error << " sim " << s->max_abs_error;
    EXPECT_TRUE(within(h->rms_error, s->rms_error)) << ch << " rms: hil " << h->rms_error << " sim " << s->rms_error;
  }
}

TEST(HilCase2, TheToleranceSeparatesADifferentControllerState) {
  const Runs& r = runs();
  ASSERT_FALSE(r.hil_fresh.empty()) << r.log;
  int outside = 0;
  for (const std::string& ch : kChannels) {
    const experiment::MetricsRow* s = experiment::find_metric(r.sim, "sfrbfnc", 1, ch);
    const experiment::MetricsRow* f = experiment::find_metric(r.hil_fresh, "sfrbfnc", 1, ch);
    ASSERT_NE(s, nullptr);
    ASSERT_NE(f, nullptr);
    outside += !within(f->max_abs_error, s->max_abs_error) || !within(f->rms_error, s->rms_error);
  }
  EXPECT_GT(outside, 0) << "the comparison would not notice a controller that skipped Case 1's learning";
}

}  // namespace
}  // namespace armbench::hw::testing
