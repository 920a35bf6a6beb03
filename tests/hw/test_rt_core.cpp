// armbench-rt's pieces without a card: the supervisor's checks and their order, the timing
// statistics, the strict hardware config (and its counts per unit against the plant's).
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <limits>
#include <set>

#include "common/config_error.hpp"
#include "hw_config.hpp"
#include "supervisor.hpp"
#include "timing_stats.hpp"

#include "plant/robot_plant.hpp"

namespace armbench::hw {
namespace {

HwConfig six_axes() {
  HwConfig c;
  c.max_consecutive_overruns = 3;
  for (int i = 0; i < 6; ++i) {
    AxisConfig a;
    a.name = "J";
    a.name.append(std::to_string(i + 1));
    a.encoder = a.dac = i;
    a.soft_lower = -100;
    a.soft_upper = 100;
    a.max_tracking_error = 5;
    a.max_speed = 200;  // units/s: 1 unit per 5 ms
    c.axes.push_back(a);
  }
  return c;
}

struct SupervisorTest : ::testing::Test {
  HwConfig cfg = six_axes();
  Supervisor sup{cfg};
  JointReadings in;
  std::array<double, 6> ref{};
  void SetUp() override { sup.start(in); }
  Trip check(int overruns = 0, bool fault = false, int stop = 0) {
    return sup.check(7, in, ref, 0.005, overruns, fault, stop);
  }
};

TEST_F(SupervisorTest, QuietWhenEverythingIsNominal) {
  in.position[0] = 0.5;
  ref[0] = 1.0;
  EXPECT_FALSE(check(2).active());
}

TEST_F(SupervisorTest, EachCheckTripsWithItsReasonAxisAndExitCode) {
  {
    in.position[3] = std::nan("");
    const Trip t = check();
    EXPECT_EQ(t.reason, TripReason::NonFinite);
    EXPECT_EQ(t.axis, 3);
    EXPECT_EQ(exit_code(t.reason), kExitNonFinite);
  }
  SetUp();
  in = JointReadings{};
  sup.start(in);
  in.position[1] = 1.5;  // 1.5 units in 5 ms > 200 units/s
  Trip t = check();
  EXPECT_EQ(t.reason, TripReason::EncoderJump);
  EXPECT_EQ(t.axis, 1);
  EXPECT_NEAR(t.value, 1.5, 1e-12);
  EXPECT_NEAR(t.limit, 1.0, 1e-12);
  EXPECT_EQ(exit_code(t.reason), kExitEncoderJump);

  in = JointReadings{};
  sup.start(in);
  in.alarm = true;
  EXPECT_EQ(check().reason, TripReason::Alarm);
  in.alarm = false;
  in.minus_limit[4] = true;
  t = check();
  EXPECT_EQ(t.reason, TripReason::LimitSwitch);
  EXPECT_EQ(t.axis, 4);
  in.minus_limit[4] = false;

  // Soft limits: approach slowly (no jump), then step over.
  cfg.axes[2].soft_upper = 0.4;
  in.position[2] = 0.5;
  ref[2] = 0.5;
  t = check();
  EXPECT_EQ(t.reason, TripReason::SoftLimit);
  EXPECT_EQ(t.axis, 2);
  cfg.axes[2].soft_upper = 100;

  ref[5] = 5.6;  // |ref - meas| = 5.6 > 5
  t = check();
  EXPECT_EQ(t.reason, TripReason::TrackingError);
  EXPECT_EQ(t.axis, 5);
  ref[5] = 0;

  EXPECT_FALSE(check(2).active());
  EXPECT_EQ(check(3).reason, TripReason::Overrun);
  EXPECT_EQ(check(0, true).reason, TripReason::ControllerFault);
  const Trip stop = check(0, false, SIGTERM);
  EXPECT_EQ(stop.reason, TripReason::Signal);
  EXPECT_EQ(stop.value, SIGTERM);
  EXPECT_NE(describe(stop, cfg).find("stop signal 15 (Terminated)"), std::string::npos) << describe(stop, cfg);
  EXPECT_EQ(exit_code(TripReason::Signal), kExitSignal);
}

TEST_F(SupervisorTest, StopSignalAndUnsafeInputsComeFirst) {
  in.alarm = true;
  ref[0] = 50;  // also a tracking error
  EXPECT_EQ(check(10, true, SIGHUP).reason, TripReason::Signal);
  EXPECT_EQ(check(10, true, 0).reason, TripReason::Alarm);
}

TEST(ExitCodes, AreDistinct) {
  std::set<int> codes;
  for (TripReason r : {TripReason::Signal, TripReason::NonFinite, TripReason::EncoderJump, TripReason::Alarm,
                       TripReason::LimitSwitch, TripReason::SoftLimit, TripReason::TrackingError, TripReason::Overrun,
                       TripReason::ControllerFault, TripReason::CardIo})
    EXPECT_TRUE(codes.insert(exit_code(r)).second) << to_string(r);
  for (int c : {kExitOk, kExitInternal, kExitBadInput, kExitNoCard, kExitCardInit, kExitSelfTestFailed,
                kExitOutputNotZero, kExitCrash})
    EXPECT_TRUE(codes.insert(c).second) << c;
}

TEST(TimingStats, SummarizeMatchesHandComputedValues) {
  std::vector<double> v;
  for (int i = 1; i <= 200; ++i) v.push_back(i);
  const StatSummary s = summarize(v);
  EXPECT_DOUBLE_EQ(s.mean, 100.5);
  EXPECT_DOUBLE_EQ(s.max, 200);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.p99, 198);                               // nearest rank: ceil(0.99 * 200) = 198th value
  EXPECT_NEAR(s.std, std::sqrt(200.0 * 201.0 / 12.0), 1e-9);  // sample std of 1..n = sqrt(n(n+1)/12)
}

TEST(TimingStats, RecorderPeriodsJitterAndOverruns) {
  TimingRecorder rec(8, 5'000'000);
  const std::int64_t ms = 1'000'000;
  // wakes at 0, 5, 11, 15 ms; the third cycle runs 7 ms and misses its next deadline.
  EXPECT_FALSE(rec.record(0, 1 * ms, 5 * ms));
  EXPECT_FALSE(rec.record(5 * ms, 6 * ms, 10 * ms));
  EXPECT_TRUE(rec.record(11 * ms, 18 * ms, 15 * ms));
  EXPECT_FALSE(rec.record(18 * ms, 19 * ms, 20 * ms));
  const TimingSummary t = rec.summary();
  EXPECT_EQ(t.period.samples, 3u);
  EXPECT_DOUBLE_EQ(t.period.mean, 6000.0);
  EXPECT_DOUBLE_EQ(t.jitter.max, 2000.0);
  EXPECT_DOUBLE_EQ(t.execution.max, 7000.0);
  // Wake-up latency against each cycle's own deadline (0, 5, 10, 15 ms): 0, 0, 1, 3 ms.
  EXPECT_DOUBLE_EQ(t.latency.max, 3000.0);
  EXPECT_DOUBLE_EQ(t.latency.mean, 1000.0);
  EXPECT_EQ(t.overruns, 1u);
  EXPECT_EQ(t.max_consecutive_overruns, 1u);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kAxes6 =
    "axes:\n"
    "  - {encoder: 0, dac: 0, counts_per_unit: 10, soft_lower: -1, soft_upper: 1, max_tracking_error: 1, max_speed: "
    "1}\n"
    "  - {encoder: 1, dac: 1, counts_per_unit: 10, soft_lower: -1, soft_upper: 1, max_tracking_error: 1, max_speed: "
    "1}\n";

TEST(HwConfig, StrictLoading) {
  const HwConfig c = load_hw_config(write_file("hw_ok.yaml", std::string("card: 1\nstart_tolerance: 0.5\n") + kAxes6));
  EXPECT_EQ(c.card, 1);
  ASSERT_EQ(c.axes.size(), 2u);
  EXPECT_EQ(c.axes[1].name, "J2");
  EXPECT_DOUBLE_EQ(c.axes[0].start_tolerance, 0.5);
  EXPECT_THROW(load_hw_config(write_file("hw_key.yaml", std::string("crad: 0\n") + kAxes6)), ConfigError);
  EXPECT_THROW(load_hw_config(write_file("hw_card.yaml", std::string("card: 4\n") + kAxes6)), ConfigError);
  EXPECT_THROW(load_hw_config(write_file("hw_mult.yaml", std::string("encoder_multiplier: 3\n") + kAxes6)),
               ConfigError);
  EXPECT_THROW(load_hw_config(write_file("hw_noaxes.yaml", "card: 0\n")), ConfigError);
  EXPECT_THROW(load_hw_config(write_file("hw_nan.yaml",
                                         "axes:\n  - {encoder: 0, dac: 0, counts_per_unit: .nan, soft_lower: -1, "
                                         "soft_upper: 1, max_tracking_error: 1, max_speed: 1}\n")),
               ConfigError);
  EXPECT_THROW(load_hw_config(write_file("hw_soft.yaml",
                                         "axes:\n  - {encoder: 0, dac: 0, counts_per_unit: 1, soft_lower: 2, "
                                         "soft_upper: 1, max_tracking_error: 1, max_speed: 1}\n")),
               ConfigError);
  try {
    load_hw_config(write_file("hw_counts.yaml",
                              "axes:\n  - {encoder: 0, dac: 0, soft_lower: -1, soft_upper: 1, max_tracking_error: 1, "
                              "max_speed: 1}\n"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("counts_per_unit"), std::string::npos) << e.what();
  }
}

TEST(HwConfig, ReadbackWiring) {
  EXPECT_TRUE(load_hw_config(write_file("rb_none.yaml", kAxes6)).readback_ad.empty());
  const HwConfig c = load_hw_config(
      write_file("rb_ok.yaml", std::string("readback: {ad_channels: [5, -1, 0, 1, 2, 3], tolerance: 0.1}\n") + kAxes6));
  EXPECT_EQ(c.readback_ad, (std::vector<int>{5, -1, 0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(c.readback_tolerance, 0.1);
  for (const char* bad :
       {"readback: {ad_channels: [0, 1, 2]}\n", "readback: {ad_channels: [0, 1, 2, 3, 4, 6]}\n",
        "readback: {ad_channels: [0, 0, 2, 3, 4, 5]}\n", "readback: {ad_channels: [0, 1, 2, 3, 4, 5], tolerance: 0}\n",
        "readback: {ad_channels: [0, 1, 2, 3, 4, 5], tolerence: 1}\n"}) {
    EXPECT_THROW(load_hw_config(write_file("rb_bad.yaml", std::string(bad) + kAxes6)), ConfigError) << bad;
  }
}

// The shipped config's counts per unit (derived from the actuator file) are the plant's own: the
// hardware seam turns the virtual card's counts back into the positions the simulator measures.
TEST(HwConfig, ShippedConfigCountsMatchThePlantEncoders) {
  const HwConfig c = load_hw_config(ARMBENCH_SOURCE_DIR "/hw/config/rt.yaml");
  ASSERT_EQ(c.axes.size(), 6u);
  EXPECT_EQ(c.readback_ad, (std::vector<int>{0, 1, 2, 3, 4, 5})) << "the shipped config verifies every output";
  const plant::RobotPlant p = plant::RobotPlant::from_files(
      ARMBENCH_SOURCE_DIR "/models/rvm1_slide.urdf", ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml", {});
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_NEAR(c.axes[j].counts_per_unit, p.counts_per_unit(j), 1e-9 * p.counts_per_unit(j)) << "J" << j + 1;
}

}  // namespace
}  // namespace armbench::hw
