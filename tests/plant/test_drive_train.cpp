// The drive train alone (link held at q = 0): backlash dead band, saturation, current limit,
// motor stiction, steady-state motor speed.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/drive_train.hpp"
#include "plant_test_util.hpp"

namespace {
using namespace armbench;

// Runs the motor against a link held at q = 0 with `volts`, out of any current contact and on until
// the transmission next touches
// (torque != 0); returns the deflection theta_m / r at that instant.
double first_contact(plant::DriveTrain& d, double volts, double dt) {
  // Leave any contact the motor is in first.
  for (int k = 0; k < 200000 && d.state().transmission_torque != 0.0; ++k) d.step(volts, 0.0, 0.0, dt);
  for (int k = 0; k < 200000; ++k) {
    const double before = d.state().angle / d.ratio();
    d.step(volts, 0.0, 0.0, dt);
    if (d.state().transmission_torque != 0.0) return before;
  }
  ADD_FAILURE() << "no contact";
  return 0.0;
}

TEST(DriveTrain, ReversingTheMotorCrossesADeadBandEqualToTheBacklash) {
  for (std::size_t joint : {1u, 3u, 5u}) {
    const auto& spec = plant_test::rvm1_actuators()[joint];
    plant::DriveTrain d(spec, false);
    d.reset(0.0);
    const double dt = 1e-6;  // fine step so the contact instant is resolved
    const double plus = first_contact(d, 0.2, dt);
    // Back off and run the other way through the gap.
    const double minus = first_contact(d, -0.2, dt);
    EXPECT_NEAR(plus, 0.5 * spec.backlash, 0.01 * spec.backlash) << "J" << joint + 1;
    EXPECT_NEAR(plus - minus, spec.backlash, 0.02 * spec.backlash) << "J" << joint + 1;
  }
}

TEST(DriveTrain, FiftyVoltsCommandedIsClampedToTenVolts) {
  const auto& spec = plant_test::rvm1_actuators()[2];
  plant::DriveTrain d(spec, true);
  d.reset(0.0);
  d.step(50.0, 0.0, 0.0, 5e-4);
  EXPECT_DOUBLE_EQ(d.state().command, 10.0);
  EXPECT_TRUE(d.state().command_saturated);
  d.step(-50.0, 0.0, 0.0, 5e-4);
  EXPECT_DOUBLE_EQ(d.state().command, -10.0);
  d.step(7.0, 0.0, 0.0, 5e-4);
  EXPECT_DOUBLE_EQ(d.state().command, 7.0);
  EXPECT_FALSE(d.state().command_saturated);
  // 50 V and 10 V give exactly the same drive.
  plant::DriveTrain a(spec, true), b(spec, true);
  a.reset(0.0);
  b.reset(0.0);
  for (int k = 0; k < 100; ++k) {
    a.step(50.0, 0.0, 0.0, 5e-4);
    b.step(10.0, 0.0, 0.0, 5e-4);
  }
  EXPECT_EQ(a.state().current, b.state().current);
  EXPECT_EQ(a.state().angle, b.state().angle);
}

TEST(DriveTrain, CurrentLimitHoldsAtStall) {
  const auto& spec = plant_test::rvm1_actuators()[2];
  plant::DriveTrain d(spec, true);
  d.reset(0.0);
  for (int k = 0; k < 2000; ++k) d.step(10.0, 0.0, 0.0, 5e-4);  // motor jammed against the held link
  EXPECT_TRUE(d.state().current_limited);
  EXPECT_NEAR(d.state().current, spec.current_limit, 1e-12);
  // 24 V / 2.9 ohm would be 8.3 A without the limit.
  EXPECT_GT(spec.supply_voltage / spec.resistance, spec.current_limit);
}

TEST(DriveTrain, TorqueBelowBreakAwayDoesNotTurnTheMotor) {
  const auto& spec = plant_test::rvm1_actuators()[1];
  // Steady current V / R gives Kt V / R of torque; choose V just below / above break-away.
  const double v_break = spec.motor_friction.breakaway * spec.resistance / spec.kt / spec.amplifier_gain;
  plant::DriveTrain below(spec, true), above(spec, true);
  below.reset(0.0);
  above.reset(0.0);
  for (int k = 0; k < 2000; ++k) {
    below.step(0.95 * v_break, 0.0, 0.0, 5e-4);
    above.step(1.05 * v_break, 0.0, 0.0, 5e-4);
  }
  EXPECT_EQ(below.state().angle, 0.0);
  EXPECT_TRUE(below.state().stuck);
  EXPECT_GT(above.state().angle, 0.0);
}

TEST(DriveTrain, NoLoadSpeedIsVoltageOverKb) {
  // Without friction and with the link following freely (inside the gap), the motor settles at
  // V / Kb: the DC motor's no-load speed.
  const auto& spec = plant_test::rvm1_actuators()[4];
  plant::DriveTrain d(spec, false);
  d.reset(0.0);
  const double dt = 1e-4;
  double q = 0.0;
  for (int k = 0; k < 20000; ++k) {
    q = d.state().angle / d.ratio();  // link glued to the motor position: no transmission load
    d.step(5.0, q, d.state().speed / d.ratio(), dt);
  }
  EXPECT_NEAR(d.state().speed, spec.amplifier_gain * 5.0 / spec.kb, 1e-6 * spec.amplifier_gain * 5.0 / spec.kb);
}

}  // namespace
