// The amplifier modes of the drive train (models/README.md "Amplifier modes"): the current loop's
// first-order response, the velocity loop's no-load speed, IR compensation's steady state, the
// defaults (voltage mode, no compensation) and the YAML keys.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <utility>

#include "common/config_error.hpp"
#include "plant/drive_train.hpp"
#include "plant_test_util.hpp"

namespace {
using namespace armbench;

// Runs a drive with the link glued to the motor (no transmission load) for `steps` of dt.
void run_free(plant::DriveTrain& d, double volts, int steps, double dt) {
  for (int k = 0; k < steps; ++k) {
    const double q = d.state().angle / d.ratio();
    d.step(volts, q, d.state().speed / d.ratio(), dt);
  }
}

TEST(AmplifierModes, CommittedModelIsVoltageModeWithoutCompensation) {
  for (const auto& a : plant_test::rvm1_actuators()) {
    EXPECT_EQ(a.amplifier_mode, model::AmplifierMode::Voltage);
    EXPECT_EQ(a.ir_compensation, 0.0);
  }
}

TEST(AmplifierModes, CurrentLoopIsFirstOrderAtItsBandwidth) {
  model::ActuatorSpec spec = plant_test::rvm1_actuators()[2];
  spec.amplifier_mode = model::AmplifierMode::Current;
  spec.current_bandwidth = 500.0;
  plant::DriveTrain d(spec, false);
  d.reset(0.0);
  const double tau = 1.0 / (2.0 * std::numbers::pi * spec.current_bandwidth);
  const double dt = tau / 50.0;
  run_free(d, 4.0, 50, dt);  // one time constant
  const double i_ref = 0.4 * spec.current_limit;
  EXPECT_NEAR(d.state().current, i_ref * (1.0 - std::exp(-1.0)), 1e-9 * i_ref);
  run_free(d, 4.0, 450, dt);  // ten time constants
  EXPECT_NEAR(d.state().current, i_ref, 1e-4 * i_ref);
}

TEST(AmplifierModes, VelocityLoopHoldsTheCommandedNoLoadSpeed) {
  model::ActuatorSpec spec = plant_test::rvm1_actuators()[3];
  spec.amplifier_mode = model::AmplifierMode::Velocity;
  plant::DriveTrain d(spec, false);
  d.reset(0.0);
  run_free(d, 5.0, 40000, 5e-5);
  const double w_ref = 0.5 * spec.supply_voltage / spec.kb;
  EXPECT_NEAR(d.state().speed, w_ref, 1e-6 * w_ref);
  EXPECT_NEAR(d.state().tach_speed, w_ref, 1e-6 * w_ref);
}

TEST(AmplifierModes, VelocityLoopRejectsFrictionBetterThanVoltageMode) {
  // Motor friction Fc loads the rotor: voltage mode loses R Fc / (kt kb) of speed, the velocity
  // loop divides that loss by (1 + G / kb).
  model::ActuatorSpec spec = plant_test::rvm1_actuators()[3];
  spec.motor_friction.viscous = 0.0;
  spec.amplifier_gain = spec.supply_voltage / spec.command_limit;  // same no-load speed in both modes
  model::ActuatorSpec vel = spec;
  vel.amplifier_mode = model::AmplifierMode::Velocity;
  plant::DriveTrain dv(spec, true), dw(vel, true);
  dv.reset(0.0);
  dw.reset(0.0);
  run_free(dv, 5.0, 40000, 5e-5);
  run_free(dw, 5.0, 40000, 5e-5);
  const double w_ref = 0.5 * spec.supply_voltage / spec.kb;
  const double loss = spec.resistance * spec.motor_friction.coulomb / (spec.kt * spec.kb);
  EXPECT_NEAR(w_ref - dv.state().speed, loss, 1e-3 * loss);
  EXPECT_NEAR(w_ref - dw.state().speed, loss / (1.0 + spec.velocity_gain), 1e-3 * loss);
}

TEST(AmplifierModes, IrCompensationCancelsItsShareOfTheResistiveDrop) {
  model::ActuatorSpec spec = plant_test::rvm1_actuators()[3];
  spec.motor_friction.viscous = 0.0;
  spec.ir_compensation = 0.5;
  plant::DriveTrain d(spec, true);
  d.reset(0.0);
  run_free(d, 5.0, 40000, 5e-5);
  const double i = spec.motor_friction.coulomb / spec.kt;  // the current that carries the friction
  const double expected = (spec.amplifier_gain * 5.0 - 0.5 * spec.resistance * i) / spec.kb;
  EXPECT_NEAR(d.state().speed, expected, 1e-3 * expected);
}

// The committed model with J3's amplifier line extended by `extra` keys.
std::string with_j3_amplifier_keys(const std::string& extra) {
  std::ifstream in(ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string line_end = "current_limit: 4.0}";
  const auto at = s.find(line_end, s.find("  J3:"));
  return s.replace(at, line_end.size(), "current_limit: 4.0, " + extra + "}");
}

TEST(AmplifierModes, ModeKeysAreReadAndCheckedFromYaml) {
  const auto set = model::parse_actuators(
      with_j3_amplifier_keys("mode: velocity, velocity_gain: 20, tach_bandwidth: 300, ir_compensation: 0.25"),
      "modes.yaml");
  EXPECT_EQ(set[2].amplifier_mode, model::AmplifierMode::Velocity);
  EXPECT_EQ(set[2].velocity_gain, 20.0);
  EXPECT_EQ(set[2].tach_bandwidth, 300.0);
  EXPECT_EQ(set[2].ir_compensation, 0.25);
  EXPECT_EQ(set[1].amplifier_mode, model::AmplifierMode::Voltage);
  for (const auto& [extra, value] : {std::pair{"mode: torque", "torque"}, std::pair{"ir_compensation: 1.5", "1.5"},
                                     std::pair{"current_bandwidth: -5", "-5"}}) {
    try {
      model::parse_actuators(with_j3_amplifier_keys(extra), "modes.yaml");
      ADD_FAILURE() << "no error for " << extra;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("modes.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("actuators.J3.amplifier."), std::string::npos) << what;
      EXPECT_NE(what.find(value), std::string::npos) << what;
    }
  }
}

}  // namespace
