// The URDF's joint ranges (what `armbench ik` uses) equal rvm1_default_limits(), and the URDF's
// link frames equal the D-H frames of DhKinematics at the documented correspondences.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/dh_kinematics.hpp"
#include "kinematics/rvm1_geometry.hpp"
#include "model/robot_model.hpp"

namespace ak = armbench::kinematics;

namespace {

const armbench::model::RobotModel& urdf() {
  static const armbench::model::RobotModel m = armbench::model::load_urdf(ARMBENCH_TEST_URDF);
  return m;
}

int link_index(const std::string& name) {
  for (std::size_t i = 0; i < urdf().links.size(); ++i)
    if (urdf().links[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no link " << name;
  return 0;
}

}  // namespace

TEST(UrdfAgreement, JointRangesEqualTheDefaultLimits) {
  const ak::JointLimits l = ak::rvm1_default_limits();
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& j = urdf().actuated_joint(i);
    EXPECT_NEAR(j.lower, l.lower[static_cast<Eigen::Index>(i)], 1e-12) << j.name;
    EXPECT_NEAR(j.upper, l.upper[static_cast<Eigen::Index>(i)], 1e-12) << j.name;
  }
}

TEST(UrdfAgreement, FlangeAndToolPointFramesEqualTheDhModel) {
  const auto fk = ak::DhKinematics::rvm1_slide();
  const ak::JointLimits l = ak::rvm1_default_limits();
  const int hand = link_index("hand"), tool = link_index("tool_point");
  std::mt19937_64 rng(5);
  for (int n = 0; n < 200; ++n) {
    std::array<double, 6> qa{};
    ak::JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = qa[i] = std::uniform_real_distribution<double>(l.lower[i], l.upper[i])(rng);
    const auto frames = armbench::model::link_frames(urdf(), qa);
    EXPECT_TRUE(frames[hand].isApprox(fk.flange_pose(q), 1e-9)) << "sample " << n;
    EXPECT_LT((frames[tool].translation() - fk.tool_position(q)).norm(), 1e-9) << "sample " << n;
  }
}
