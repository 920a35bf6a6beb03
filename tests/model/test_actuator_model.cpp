// The actuator YAML: the shipped file loads with the documented derived quantities, and each
// kind of bad input is a ConfigError naming file, field and value.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include "common/config_error.hpp"
#include "model/actuator_model.hpp"
#include "model/actuator_schema.hpp"
#include "model/actuator_writer.hpp"

namespace {
using namespace armbench;
const std::string kYaml = ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << "fixture: '" << from << "' not found";
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

void expect_error(const std::string& text, const std::string& field, const std::string& value) {
  try {
    model::parse_actuators(text, "bad.actuators.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.actuators.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(field), std::string::npos) << what;
    EXPECT_NE(what.find(value), std::string::npos) << what;
    EXPECT_GT(e.line(), 0) << what;
  }
}

TEST(ActuatorModel, ShippedFileLoads) {
  const auto set = model::load_actuators(kYaml);
  EXPECT_EQ(set[0].kind, JointKind::Prismatic);
  // 10 mm lead: 2 pi / 0.01 motor rad per metre.
  EXPECT_NEAR(set[0].ratio(), 2 * std::numbers::pi / 0.010, 1e-9);
  EXPECT_NEAR(set[2].ratio(), 360.0, 0.0);
  // 200 PPR x4 on the motor: 800 counts per motor revolution.
  EXPECT_NEAR(set[1].counts_per_motor_rad() * 2 * std::numbers::pi, 800.0, 1e-9);
  for (const auto& a : set) {
    EXPECT_EQ(a.command_limit, 10.0);
    EXPECT_GE(a.motor_friction.breakaway, a.motor_friction.coulomb);
  }
}

TEST(ActuatorModelBadInput, NonPositiveGearRatio) {
  expect_error(replace_once(read(kYaml), "gear_ratio: 360.0", "gear_ratio: 0"), "actuators.J3.transmission.gear_ratio",
               "0");
  expect_error(replace_once(read(kYaml), "gear_ratio: 216.0", "gear_ratio: -216"),
               "actuators.J2.transmission.gear_ratio", "-216");
}

TEST(ActuatorModelBadInput, TheMessageNamesTheBound) {
  expect_error(replace_once(read(kYaml), "kt: 0.040", "kt: -0.040"), "actuators.J5.motor.kt",
               "must be in (0, inf) N m/A");
  expect_error(replace_once(read(kYaml), "ppr: 96,", "ppr: 2000000,"), "actuators.J5.encoder.ppr",
               "must be in [1, 1e+06] pulses/rev (work bound)");
}

TEST(ActuatorModelBadInput, UnknownKey) {
  expect_error(replace_once(read(kYaml), "encoder: {ppr: 96,", "encoder: {ppr: 96, index_pulse: 1,"), "index_pulse",
               "");
}

TEST(ActuatorModelBadInput, MistypedKey) {
  // 'resistence' instead of 'resistance': the unknown key is named.
  expect_error(replace_once(read(kYaml), "resistance: 6.2", "resistence: 6.2"), "resistence", "");
}

TEST(ActuatorModelBadInput, NaN) {
  expect_error(replace_once(read(kYaml), "kt: 0.040", "kt: .nan"), "actuators.J5.motor.kt", ".nan");
}

TEST(ActuatorModelBadInput, WrongType) {
  expect_error(replace_once(read(kYaml), "backlash: 1.0e-5", "backlash: lots"), "actuators.J1.transmission.backlash",
               "lots");
}

TEST(ActuatorModelBadInput, MissingJointAndBadQuadrature) {
  std::string text = read(kYaml);
  text = text.substr(0, text.find("  J6:"));
  expect_error(text, "J6", "");
  expect_error(replace_once(read(kYaml), "quadrature: 4}", "quadrature: 3}"), "quadrature", "3");
}

TEST(ActuatorModelBadInput, BreakawayBelowCoulomb) {
  expect_error(replace_once(read(kYaml), "breakaway: 0.39", "breakaway: 0.1"), "breakaway", "0.1");
}

}  // namespace

namespace {

TEST(ActuatorWriter, WrittenModelReadsBackBitForBit) {
  using namespace armbench;
  auto set = model::load_actuators(kYaml);
  set[2].amplifier_mode = model::AmplifierMode::Velocity;
  set[2].rotor_inertia = 1.2345678901234567e-5;
  set[0].screw_lead = 0.0101;
  set[4].ir_compensation = 0.3;
  const std::string text = model::actuator_yaml(set, {"written by the test"});
  const auto back = model::parse_actuators(text, "written.yaml");
  const auto& schema = model::actuator_schema();
  for (const auto& p : schema.parameters()) EXPECT_EQ(p.get(back), p.get(set)) << p.spec.key;
  EXPECT_EQ(back[2].amplifier_mode, model::AmplifierMode::Velocity);
  EXPECT_EQ(model::actuator_yaml(back, {"written by the test"}), text);
}

}  // namespace
