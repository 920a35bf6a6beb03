// The drive-train parameter schema: every value of the actuator file is declared, per joint,
// with its unit and physical bounds, and can be read and set by key ("J1.motor.kt").
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "model/actuator_model.hpp"
#include "model/actuator_schema.hpp"

namespace {
using namespace armbench;
const std::string kYaml = ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml";

TEST(ActuatorSchema, EveryValueOfTheShippedFileIsDeclaredAndReadable) {
  const auto& s = model::actuator_schema();
  const model::ActuatorSet set = model::load_actuators(kYaml);
  std::set<std::string> keys;
  for (const auto& p : s.parameters()) {
    EXPECT_TRUE(keys.insert(p.spec.key).second) << p.spec.key;
    EXPECT_EQ(p.shape, params::Shape::PerJoint) << p.spec.key;
    // The amplifier-mode keys are optional: absent, they keep the voltage-mode amplifier every
    // committed result was made with (models/README.md "Amplifier modes").
    const bool mode_key = p.spec.key == "amplifier.mode" || p.spec.key == "amplifier.current_bandwidth" ||
                          p.spec.key == "amplifier.velocity_gain" || p.spec.key == "amplifier.tach_bandwidth" ||
                          p.spec.key == "amplifier.ir_compensation";
    EXPECT_EQ(p.spec.required, !mode_key) << p.spec.key;
    EXPECT_FALSE(p.spec.source.empty()) << p.spec.key;
    EXPECT_TRUE(!p.spec.unit.empty() || p.type == params::Type::Choice) << p.spec.key;
  }
  EXPECT_EQ(s.get(set, "J1.motor.kt"), 0.053);
  EXPECT_EQ(s.get(set, "J5.motor.kt"), 0.040);
  EXPECT_EQ(s.get(set, "J1.transmission.screw_lead"), 0.010);
  EXPECT_EQ(s.get(set, "J6.encoder.ppr"), 96.0);
  EXPECT_EQ(s.get(set, "J3.friction.joint.smoothing_velocity"), 0.01);
  EXPECT_EQ(s.find("transmission.stiffness")->spec.unit_prismatic, "N/m");
}

TEST(ActuatorSchema, SetByKeyIsBoundsCheckedPerJoint) {
  const auto& s = model::actuator_schema();
  model::ActuatorSet set = model::load_actuators(kYaml);
  s.set(set, "J1.motor.kt", 0.04);
  EXPECT_EQ(set[0].kt, 0.04);
  EXPECT_EQ(set[1].kt, 0.053);          // the other joints keep theirs
  s.set(set, "motor.resistance", 3.0);  // no joint: every joint
  for (const auto& a : set) EXPECT_EQ(a.resistance, 3.0);
  try {
    s.set(set, "J2.motor.kt", -0.04);
    FAIL() << "accepted a negative torque constant";
  } catch (const params::ParameterError& e) {
    EXPECT_EQ(e.key(), "J2.motor.kt");
    EXPECT_NE(std::string(e.what()).find("must be in (0, inf) N m/A"), std::string::npos) << e.what();
  }
  EXPECT_EQ(set[1].kt, 0.053);
  EXPECT_THROW(s.set(set, "J2.transmission.screw_lead", 0.01), params::ParameterError);  // revolute: no screw
  EXPECT_THROW(s.set(set, "J7.motor.kt", 0.04), params::ParameterError);
  EXPECT_THROW(s.set(set, "J1.encoder.quadrature", 3.0), params::ParameterError);
  s.set(set, "J1.encoder.quadrature", 2.0);
  EXPECT_EQ(set[0].quadrature, 2);
  s.set(set, "J4.friction.joint.breakaway", 0.1);  // below its coulomb: a constraint of the whole set
  try {
    s.check(set);
    FAIL() << "breakaway below coulomb accepted";
  } catch (const params::ParameterError& e) {
    EXPECT_EQ(e.key(), "J4.friction.joint.breakaway");
  }
}

TEST(ActuatorSchema, ModelsReadmeGivesTheReasoningOfEveryParameter) {
  // models/README.md keeps the reasoning per parameter; the values and bounds are generated.
  std::ifstream in(ARMBENCH_SOURCE_DIR "/models/README.md");
  std::stringstream text;
  text << in.rdbuf();
  for (const auto& p : model::actuator_schema().parameters())
    EXPECT_NE(text.str().find("`" + p.spec.key + "`"), std::string::npos) << p.spec.key << " has no reasoning";
}

}  // namespace
