// The Bullet multibody's link frames equal the URDF tree's (and the D-H model's) link frames.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/dh_kinematics.hpp"
#include "plant/multibody_world.hpp"
#include "plant_test_util.hpp"

namespace {
using namespace armbench;

TEST(MultibodyFrames, BulletLinkFramesEqualUrdfFramesOverRandomConfigurations) {
  const auto& m = plant_test::rvm1();
  plant::MultibodyOptions opt;
  opt.self_collision = true;  // colliders built too
  plant::MultibodyWorld world(m, opt);
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    std::array<double, kNumJoints> q{}, qd{};
    for (std::size_t i = 0; i < kNumJoints; ++i)
      q[i] = std::uniform_real_distribution<double>(m.actuated_joint(i).lower, m.actuated_joint(i).upper)(rng);
    world.set_state(q, qd);
    const auto urdf = model::link_frames(m, q);
    for (std::size_t li = 0; li < m.links.size(); ++li)
      worst = std::max(worst, (world.link_frame(li).matrix() - urdf[li].matrix()).cwiseAbs().maxCoeff());
    for (std::size_t i = 0; i < kNumJoints; ++i) EXPECT_DOUBLE_EQ(world.q(i), q[i]);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(MultibodyFrames, BulletToolPointEqualsDhToolPoint) {
  const auto& m = plant_test::rvm1();
  plant::MultibodyWorld world(m, {});
  const auto dh = kinematics::DhKinematics::rvm1_slide();
  std::mt19937_64 rng(12);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    std::array<double, kNumJoints> q{}, qd{};
    kinematics::JointVector qv;
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      q[i] = std::uniform_real_distribution<double>(m.actuated_joint(i).lower, m.actuated_joint(i).upper)(rng);
      qv[static_cast<int>(i)] = q[i];
    }
    world.set_state(q, qd);
    worst = std::max(
        worst,
        (world.link_frame(m.link_index("tool_point")).matrix() - dh.tool_pose(qv).matrix()).cwiseAbs().maxCoeff());
    worst = std::max(
        worst, (world.link_frame(m.link_index("hand")).matrix() - dh.flange_pose(qv).matrix()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(MultibodyFrames, SelfCollisionFindsNoContactAtHomeButFindsAFoldedArm) {
  const auto& m = plant_test::rvm1();
  plant::MultibodyOptions opt;
  opt.self_collision = true;
  opt.gravity = false;
  {
    plant::MultibodyWorld world(m, opt);
    world.set_state({0, 0, 0.35, -0.52, 0.17, 0}, {});
    world.step(5e-4);
    EXPECT_EQ(world.contact_count(), 0);
  }
  {
    // Shoulder at +100 deg and the elbow folded to +30 deg (past its +10 deg stop, so limits
    // off) put the hand into the carriage and the rail (tool point at z = -13 mm).
    opt.joint_limits = false;
    plant::MultibodyWorld world(m, opt);
    world.set_state({0, 0, 100 * 0.017453292519943295, 30 * 0.017453292519943295, 0.0, 0}, {});
    world.step(5e-4);
    EXPECT_GT(world.contact_count(), 0);
  }
}

TEST(MultibodyFrames, FramesFollowTheSimulationAfterSteps) {
  // After stepping (arm falling under gravity without drives), Bullet's frames still equal the
  // URDF frames evaluated at Bullet's joint positions.
  const auto& m = plant_test::rvm1();
  plant::MultibodyWorld world(m, {});
  world.set_state({0.0, 0.3, 0.2, -0.4, 0.1, 0.5}, {});
  for (int k = 0; k < 400; ++k) world.step(5e-4);
  std::array<double, kNumJoints> q{};
  for (std::size_t i = 0; i < kNumJoints; ++i) q[i] = world.q(i);
  EXPECT_GT(std::abs(q[2] - 0.2) + std::abs(q[3] + 0.4), 1e-3);  // it did move
  const auto urdf = model::link_frames(m, q);
  for (std::size_t li = 0; li < m.links.size(); ++li)
    EXPECT_LT((world.link_frame(li).matrix() - urdf[li].matrix()).cwiseAbs().maxCoeff(), 1e-9) << m.links[li].name;
}

}  // namespace
