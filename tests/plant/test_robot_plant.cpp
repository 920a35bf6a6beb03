// The assembled plant: saturation, joint friction break-away, backlash seen through the encoder,
// encoder quantization, seeded noise, determinism, input validation, stability of the coupled
// drive/link integration.
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"
#include "plant/robot_plant.hpp"
#include "plant_test_util.hpp"

namespace {
using namespace armbench;
using plant::PlantOptions;
using plant::RobotPlant;

RobotPlant make(PlantOptions o = {}) { return RobotPlant(plant_test::rvm1(), plant_test::rvm1_actuators(), o); }
const std::array<double, 6> kHome{0, 0, 20, -30, 10, 0};  // mm, deg

TEST(RobotPlant, FiftyVoltsGivesTheTenVoltClamp) {
  auto p = make();
  p.reset(kHome);
  p.set_voltage(std::array<double, 6>{50, -50, 50, -50, 50, -50});
  p.advance(0.002);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const auto s = p.motor_state(i);
    EXPECT_DOUBLE_EQ(std::abs(s.command), 10.0) << i;
    EXPECT_TRUE(s.command_saturated) << i;
    EXPECT_LE(std::abs(s.voltage), plant_test::rvm1_actuators()[i].supply_voltage + 1e-12);
  }
}

// Bullet's iterative constraint solver leaves a tiny velocity residual in the friction motors.
constexpr double kCreep = 1e-9;

TEST(RobotPlant, JointTorqueBelowBreakAwayDoesNotMoveTheJoint) {
  // Drives removed, gravity off: only the joint-side friction resists an external torque. With
  // the exact (constraint) stiction a joint does not creep at all.
  PlantOptions o;
  o.actuators = false;
  o.gravity = false;
  o.exact_joint_stiction = true;
  for (std::size_t joint : {0u, 1u, 2u, 4u}) {
    const double fs = plant_test::rvm1_actuators()[joint].joint_friction.breakaway;
    for (double factor : {0.9, 1.2}) {
      auto p = make(o);
      p.reset(kHome);
      std::array<double, 6> tau{};
      tau[joint] = factor * fs;
      p.set_external_torque(tau);
      const double q0 = p.joint_state(joint).q;
      p.advance(0.5);
      const double moved = std::abs(p.joint_state(joint).q - q0);
      if (factor < 1.0)
        EXPECT_LT(moved, kCreep) << "J" << joint + 1 << " crept under " << factor << " x break-away";
      else
        EXPECT_GT(moved, 1e-4) << "J" << joint + 1 << " stuck above break-away";
    }
  }
}

TEST(RobotPlant, VoltageBelowMotorBreakAwayLeavesTheEncoderStill) {
  PlantOptions o;
  o.gravity = false;
  auto p = make(o);
  p.reset(kHome);
  const auto& a = plant_test::rvm1_actuators()[1];
  const double v_break = a.motor_friction.breakaway * a.resistance / a.kt / a.amplifier_gain;
  p.set_voltage(std::array<double, 6>{0, 0.9 * v_break, 0, 0, 0, 0});
  const auto c0 = p.encoder_count(1);
  p.advance(0.5);
  EXPECT_EQ(p.encoder_count(1), c0);
  p.set_voltage(std::array<double, 6>{0, 3 * v_break, 0, 0, 0, 0});
  p.advance(0.5);
  EXPECT_GT(p.encoder_count(1), c0 + 10);
}

TEST(RobotPlant, ReversingTheWaistMotorCrossesTheBacklashBeforeTheLinkFollows) {
  // Gravity does not load the (vertical) waist axis. Run the motor forward until its gear flank
  // touches, reverse at once: the motor (and so the encoder) travels through the dead band while
  // the link, held by its friction, stays where it is, until the other flank touches. The width
  // is measured between the two touch-downs (where contact starts, the damping pushes the same
  // way as the spring, so "torque != 0" marks the geometric flank exactly). Exact joint stiction
  // so that the link really stands still while the motor crosses the gap.
  PlantOptions o;
  o.exact_joint_stiction = true;
  auto p = make(o);
  p.reset(kHome);
  const auto& a = plant_test::rvm1_actuators()[1];
  double step_travel = 0.0, previous = p.motor_state(1).deflection;
  auto track = [&]() {
    const double d = p.motor_state(1).deflection;
    step_travel = std::max(step_travel, std::abs(d - previous));
    previous = d;
  };
  p.set_voltage(std::array<double, 6>{0, 0.4, 0, 0, 0, 0});
  for (int k = 0; k < 8000 && p.motor_state(1).transmission_torque <= 0.0; ++k) {
    p.step();
    track();
  }
  ASSERT_GT(p.motor_state(1).transmission_torque, 0.0) << "the + flank never touched";
  const double plus = p.motor_state(1).deflection;
  const std::int64_t count_plus = p.encoder_count(1);
  const double link_at_plus = p.joint_state(1).q;
  double link_span = 0.0;
  p.set_voltage(std::array<double, 6>{0, -0.4, 0, 0, 0, 0});
  bool left = false;
  for (int k = 0; k < 8000; ++k) {
    p.step();
    track();
    link_span = std::max(link_span, std::abs(p.joint_state(1).q - link_at_plus));
    const double tau = p.motor_state(1).transmission_torque;
    if (tau == 0.0) left = true;
    if (left && tau < 0.0) break;
  }
  ASSERT_LT(p.motor_state(1).transmission_torque, 0.0) << "the - flank never touched";
  const double minus = p.motor_state(1).deflection;
  const std::int64_t count_minus = p.encoder_count(1);
  // Each touch-down is seen at the first step past the flank: wider by < one step's travel each.
  ASSERT_LT(step_travel, 0.1 * a.backlash);
  EXPECT_GE(plus - minus, a.backlash);
  EXPECT_LE(plus - minus, a.backlash + 2 * step_travel);
  // Meanwhile the link hardly moved: the encoder saw motion the link did not make.
  EXPECT_LT(link_span, 0.05 * a.backlash);
  const double counts_per_rad = a.ratio() * a.counts_per_motor_rad();
  const double counts_per_gap = a.backlash * counts_per_rad;
  EXPECT_GT(counts_per_gap, 10.0);
  EXPECT_NEAR(static_cast<double>(count_plus - count_minus), counts_per_gap,
              1.0 + (2 * step_travel + link_span) * counts_per_rad);
}

TEST(RobotPlant, MeasuredPositionsAreEncoderQuantized) {
  PlantOptions o;
  o.actuators = false;  // the motor rigidly follows the link: measurement = quantized truth
  o.gravity = false;
  auto p = make(o);
  const std::array<double, 6> q0{123.4567, 12.34567, 23.4567, -34.5678, 45.6789, -56.789};
  p.reset(q0);
  std::array<double, 6> meas{};
  p.measured_positions(meas);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const double cpu = p.counts_per_unit(i);
    EXPECT_NEAR(meas[i], q0[i], 0.5 / cpu + 1e-12) << i;
    EXPECT_DOUBLE_EQ(meas[i] * cpu, std::round(meas[i] * cpu)) << i;  // an integer count
    EXPECT_EQ(static_cast<double>(p.encoder_count(i)), std::round(q0[i] * cpu)) << i;
  }
  // Resolutions documented in models/README.md: 800 counts per waist motor rev x 216.
  EXPECT_NEAR(p.counts_per_unit(1), 800.0 * 216.0 / 360.0, 1e-9);
  EXPECT_NEAR(p.counts_per_unit(0), 4000.0 / 10.0, 1e-9);  // 1000 PPR x4 per 10 mm lead
}

TEST(RobotPlant, SameConfigurationGivesIdenticalRunsAndNoiseFollowsTheSeed) {
  auto run = [](std::uint64_t seed, double noise) {
    PlantOptions o;
    o.encoder_noise_counts = noise;
    o.noise_seed = seed;
    auto p = make(o);
    p.reset(kHome);
    std::vector<double> trace;
    std::array<double, 6> meas{};
    for (int k = 0; k < 200; ++k) {
      const double v = 3.0 * std::sin(0.05 * k);
      p.set_voltage(std::array<double, 6>{v, -v, v, v, -v, v});
      p.advance(0.005);
      p.measured_positions(meas);
      trace.insert(trace.end(), meas.begin(), meas.end());
    }
    return trace;
  };
  EXPECT_EQ(run(1, 0.0), run(1, 0.0));
  EXPECT_EQ(run(1, 0.0), run(2, 0.0));  // the seed matters only with noise
  EXPECT_EQ(run(3, 2.0), run(3, 2.0));
  EXPECT_NE(run(3, 2.0), run(4, 2.0));
  EXPECT_NE(run(3, 2.0), run(3, 0.0));
}

TEST(RobotPlant, ResetRejectsPositionsOutsideTheRange) {
  auto p = make();
  EXPECT_THROW(p.reset(std::array<double, 6>{600, 0, 0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(p.reset(std::array<double, 6>{0, 0, 0, 50, 0, 0}), std::invalid_argument);
  EXPECT_THROW(p.reset(std::array<double, 6>{0, NAN, 0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(p.reset(std::array<double, 5>{0, 0, 0, 0, 0}), std::invalid_argument);
  EXPECT_NO_THROW(p.reset(kHome));
  EXPECT_EQ(p.time(), 0.0);
}

TEST(RobotPlant, AdvanceCountsSteps) {
  auto p = make();
  p.reset(kHome);
  p.advance(0.005);  // one 200 Hz controller period
  EXPECT_EQ(p.step_count(), 10u);
  EXPECT_DOUBLE_EQ(p.time(), 0.005);
}

TEST(RobotPlant, CoupledIntegrationStaysStableUnderStepsAndHalvingTheStepAgrees) {
  // Stability of the explicit transmission coupling at the default step (models/README.md):
  // a bang-bang voltage excites every drive; the run stays finite and bounded, and halving
  // physics_dt reproduces the joint trajectory closely.
  auto run = [](double dt) {
    PlantOptions o;
    o.physics_dt = dt;
    auto p = make(o);
    p.reset(kHome);
    for (int k = 0; k < 100; ++k) {
      const double v = (k / 10) % 2 == 0 ? 6.0 : -6.0;
      p.set_voltage(std::array<double, 6>{v, v, v, -v, v, -v});
      p.advance(0.005);
      for (std::size_t i = 0; i < kNumJoints; ++i) {
        EXPECT_TRUE(std::isfinite(p.joint_state(i).q));
        EXPECT_LT(std::abs(p.motor_state(i).deflection), 0.05) << "transmission blew up, joint " << i;
      }
    }
    std::array<double, 6> q{};
    for (std::size_t i = 0; i < kNumJoints; ++i) q[i] = p.joint_state(i).q;
    return q;
  };
  const auto coarse = run(5e-4), fine = run(2.5e-4);
  for (std::size_t i = 0; i < kNumJoints; ++i) EXPECT_NEAR(coarse[i], fine[i], 2e-3) << "joint " << i;
}

TEST(RobotPlant, LinkFramesFollowTheJoints) {
  auto p = make();
  p.reset(kHome);
  std::array<double, 6> q{};
  units::joints_to_si(kHome, q);
  const auto expected = model::link_frames(p.model(), q);
  for (std::size_t li = 0; li < p.model().links.size(); ++li)
    EXPECT_LT((p.link_frame(li).matrix() - expected[li].matrix()).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace

namespace {

TEST(RobotPlant, JointLimitsStopTheJoint) {
  // Drives removed, gravity off: a torque pushing the elbow past its +10 deg stop is held there.
  PlantOptions o;
  o.actuators = false;
  o.gravity = false;
  o.friction = false;
  auto p = make(o);
  p.reset(kHome);
  p.set_external_torque(std::array<double, 6>{0, 0, 0, 5.0, 0, 0});
  p.advance(1.0);
  const double upper = p.model().actuated_joint(3).upper;
  EXPECT_NEAR(p.joint_state(3).q, upper, 2e-3);  // at the stop (constraint softness allowed)
  EXPECT_LT(p.joint_state(3).q, upper + 2e-3);
  EXPECT_LT(std::abs(p.joint_state(3).qd), 1e-2);
}

}  // namespace
