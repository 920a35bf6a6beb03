// Loading and validating the URDF: the real model's contents, and each kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/config_error.hpp"
#include "common/units.hpp"
#include "model/robot_model.hpp"

namespace {
using namespace armbench;
const std::string kUrdf = ARMBENCH_SOURCE_DIR "/models/rvm1_slide.urdf";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to a temporary file and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << "test fixture: '" << from << "' not in the URDF";
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

// Expects load_urdf to throw a ConfigError naming the file, containing `field` and `value`.
void expect_config_error(const std::string& path, const std::string& field, const std::string& value) {
  try {
    model::load_urdf(path);
    FAIL() << "no error for " << path;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(field), std::string::npos) << what;
    EXPECT_NE(what.find(value), std::string::npos) << what;
  }
}

TEST(RobotModel, LoadsTheSixJointsInOrderWithTheirLimits) {
  const auto m = model::load_urdf(kUrdf);
  ASSERT_EQ(m.name, "rvm1_slide");
  const std::array<double, 6> lo{-500, -150, -30, -100, -90, -180}, hi{500, 150, 100, 10, 90, 180},
      vel{400, 120, 72, 109, 100, 163};
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const auto& j = m.actuated_joint(i);
    EXPECT_EQ(j.name, model::kActuatedJointNames[i]);
    EXPECT_EQ(j.kind, kJointKinds[i]);
    EXPECT_NEAR(units::to_controller(j.kind, j.lower), lo[i], 1e-9);
    EXPECT_NEAR(units::to_controller(j.kind, j.upper), hi[i], 1e-9);
    EXPECT_NEAR(units::to_controller(j.kind, j.velocity_limit), vel[i], 1e-9);
  }
  // Parents precede children; each link's parent joint points back at it.
  for (std::size_t li = 1; li < m.links.size(); ++li) {
    const auto& j = m.joints[m.links[li].parent_joint];
    EXPECT_EQ(j.child_link_index, static_cast<int>(li));
    EXPECT_LT(j.parent_link_index, static_cast<int>(li));
  }
}

TEST(RobotModel, MassesArePlausible) {
  const auto m = model::load_urdf(kUrdf);
  // Arm (everything the carriage carries) about 19 kg; the carriage link holds the slide
  // carriage (3 kg) plus the fixed RV-M1 base (7.6 kg).
  const double carriage_plate = 3.0;
  const double arm = m.moving_mass() - carriage_plate;
  EXPECT_NEAR(arm, 19.0, 0.5);
  // The rail (base_link) is fixed to the world and carries no <inertial> (KDL rejects a root
  // inertia; its mass never enters the fixed-base dynamics): every kilogram moves.
  EXPECT_DOUBLE_EQ(m.total_mass(), m.moving_mass());
  for (const auto& l : m.links) {
    EXPECT_GE(l.mass, 0.0) << l.name;
    if (l.name != "tool_point") {
      EXPECT_FALSE(l.collisions.empty()) << l.name;
    }
    EXPECT_FALSE(l.visuals.empty()) << l.name;
  }
}

TEST(RobotModel, InertiaOfAPrimitiveLinkMatchesTheSolidFormula) {
  // The roll link is a single solid cylinder (r 0.03, length 0.072, 0.3 kg): independent check of
  // the generator's formula.
  const auto m = model::load_urdf(kUrdf);
  const auto& l = m.links[m.link_index("roll_link")];
  const double r = 0.03, len = 0.072, mass = 0.3;
  EXPECT_NEAR(l.mass, mass, 1e-12);
  EXPECT_NEAR(l.inertia(0, 0), mass * (3 * r * r + len * len) / 12, 1e-9);
  EXPECT_NEAR(l.inertia(2, 2), mass * r * r / 2, 1e-9);
  EXPECT_NEAR(l.inertial_origin.translation().z(), len / 2, 1e-12);
}

TEST(RobotModelBadInput, MissingFile) { expect_config_error("/nonexistent/robot.urdf", "", "/nonexistent/robot.urdf"); }

TEST(RobotModelBadInput, MalformedXml) {
  const auto path = write_temp("malformed.urdf", read(kUrdf).substr(0, 2000));
  expect_config_error(path, "robot", "malformed URDF");
}

TEST(RobotModelBadInput, MissingJoint) {
  // Renaming the elbow removes J4.
  const auto path =
      write_temp("missing_joint.urdf", replace_once(read(kUrdf), "joint name=\"elbow\"", "joint name=\"elbo\""));
  expect_config_error(path, "joint[elbow]", "missing joint J4");
}

TEST(RobotModelBadInput, WrongJointType) {
  const auto path = write_temp("wrong_type.urdf", replace_once(read(kUrdf), "name=\"slide\" type=\"prismatic\"",
                                                               "name=\"slide\" type=\"revolute\""));
  expect_config_error(path, "joint[slide]/type", "J1 must be prismatic");
}

TEST(RobotModelBadInput, NegativeMass) {
  const auto path =
      write_temp("negative_mass.urdf", replace_once(read(kUrdf), "<mass value=\"3.5\"/>", "<mass value=\"-3.5\"/>"));
  expect_config_error(path, "link[upper_arm]/inertial/mass", "-3.5");
}

TEST(RobotModelBadInput, InertiaBreakingTheTriangleInequality) {
  // The roll link's izz raised far above ixx + iyy.
  std::string text = read(kUrdf);
  const auto pos = text.find("<link name=\"roll_link\">");
  const auto ipos = text.find("izz=\"", pos);
  const auto end = text.find('"', ipos + 5);
  text.replace(ipos, end - ipos + 1, "izz=\"0.5\"");
  const auto path = write_temp("triangle.urdf", text);
  expect_config_error(path, "link[roll_link]/inertial/inertia", "triangle inequality");
}

TEST(RobotModelBadInput, NonPositiveDefiniteInertia) {
  std::string text = read(kUrdf);
  const auto pos = text.find("<link name=\"forearm\">");
  const auto ipos = text.find("ixx=\"", pos);
  const auto end = text.find('"', ipos + 5);
  text.replace(ipos, end - ipos + 1, "ixx=\"-0.01\"");
  const auto path = write_temp("not_pd.urdf", text);
  expect_config_error(path, "link[forearm]/inertial/inertia", "positive definite");
}

TEST(LinkFrames, SlideMovesTheCarriageAlongXAndWaistTurnsAboutZ) {
  const auto m = model::load_urdf(kUrdf);
  const auto f0 = model::link_frames(m, {0, 0, 0, 0, 0, 0});
  const auto f1 = model::link_frames(m, {0.1, 0, 0, 0, 0, 0});
  const int tool = m.link_index("tool_point");
  EXPECT_TRUE((f1[tool].translation() - f0[tool].translation()).isApprox(Eigen::Vector3d(0.1, 0, 0), 1e-12));
  // A +90 deg waist turn takes the tool from -y (reach 0.352 m) to +x.
  const auto f2 = model::link_frames(m, {0, units::rad_from_deg(90), 0, 0, 0, 0});
  EXPECT_TRUE(f2[tool].translation().isApprox(Eigen::Vector3d(0.3 + 0.352, 0, 0.55), 1e-12));
}

}  // namespace
