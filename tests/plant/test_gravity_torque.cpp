// Static gravity: the generalized gravity forces computed by hand from the URDF model
//   Q_i = sum over links l distal to joint i of  m_l g . d c_l / d q_i,
//   d c / d q_i = a_i x (c - o_i) (revolute) or a_i (prismatic),
// applied with the opposite sign, hold Bullet's multibody still: the joint accelerations from rest
// shrink by at least 1e6 relative to the uncompensated fall.
#include <gtest/gtest.h>

#include <random>

#include "plant/multibody_world.hpp"
#include "plant_test_util.hpp"

namespace {
using namespace armbench;

bool is_descendant(const model::RobotModel& m, int link, int ancestor) {
  for (int l = link; l >= 0;) {
    if (l == ancestor) return true;
    const int j = m.links[l].parent_joint;
    l = j < 0 ? -1 : m.joints[j].parent_link_index;
  }
  return false;
}

std::array<double, kNumJoints> gravity_forces(const model::RobotModel& m, const std::array<double, kNumJoints>& q) {
  const Eigen::Vector3d g(0, 0, -9.81);
  const auto frames = model::link_frames(m, q);
  std::array<double, kNumJoints> Q{};
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const auto& j = m.actuated_joint(i);
    const Eigen::Isometry3d jf = frames[j.child_link_index];
    const Eigen::Vector3d a = jf.linear() * j.axis, o = jf.translation();
    for (std::size_t li = 0; li < m.links.size(); ++li) {
      if (!is_descendant(m, static_cast<int>(li), j.child_link_index)) continue;
      const auto& l = m.links[li];
      const Eigen::Vector3d c = (frames[li] * l.inertial_origin).translation();
      const Eigen::Vector3d dc = j.kind == JointKind::Prismatic ? a : Eigen::Vector3d(a.cross(c - o));
      Q[i] += l.mass * g.dot(dc);
    }
  }
  return Q;
}

// Joint velocities after one step of dt from rest at q with torques tau.
std::array<double, kNumJoints> velocity_after_step(const std::array<double, kNumJoints>& q,
                                                   const std::array<double, kNumJoints>& tau) {
  plant::MultibodyWorld world(plant_test::rvm1(), {});
  world.set_state(q, {});
  for (std::size_t i = 0; i < kNumJoints; ++i) world.add_joint_torque(i, tau[i]);
  world.step(1e-3);
  std::array<double, kNumJoints> qd{};
  for (std::size_t i = 0; i < kNumJoints; ++i) qd[i] = world.qd(i);
  return qd;
}

TEST(GravityTorque, HandComputedGravityHoldsTheArmAtSeveralPoses) {
  const auto& m = plant_test::rvm1();
  std::mt19937_64 rng(5);
  for (int pose = 0; pose < 8; ++pose) {
    std::array<double, kNumJoints> q{};
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const auto& j = m.actuated_joint(i);
      const double margin = 0.05 * (j.upper - j.lower);  // stay clear of the limit constraints
      q[i] = std::uniform_real_distribution<double>(j.lower + margin, j.upper - margin)(rng);
    }
    const auto Q = gravity_forces(m, q);
    std::array<double, kNumJoints> hold{}, none{};
    for (std::size_t i = 0; i < kNumJoints; ++i) hold[i] = -Q[i];
    const auto fall = velocity_after_step(q, none);
    const auto held = velocity_after_step(q, hold);
    double fall_norm = 0, held_norm = 0;
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      fall_norm = std::max(fall_norm, std::abs(fall[i]));
      held_norm = std::max(held_norm, std::abs(held[i]));
    }
    EXPECT_GT(fall_norm, 1e-4) << "pose " << pose;  // gravity really acts
    EXPECT_LT(held_norm, 1e-6 * fall_norm) << "pose " << pose;
    // The slide axis is horizontal: no gravity force on J1; the waist axis is vertical: none on J2.
    EXPECT_NEAR(Q[0], 0.0, 1e-12);
    EXPECT_NEAR(Q[1], 0.0, 1e-12);
  }
}

TEST(GravityTorque, ShoulderTorqueAtTheReferencePoseByHand) {
  // q = 0: upper arm vertical, forearm + wrist + hand horizontal toward -y. The shoulder axis is
  // world x; the horizontal moment arm of every distal COM is its -y offset from the shoulder.
  const auto& m = plant_test::rvm1();
  const auto Q = gravity_forces(m, {0, 0, 0, 0, 0, 0});
  double expected = 0.0;
  const auto frames = model::link_frames(m, {0, 0, 0, 0, 0, 0});
  for (const char* name : {"upper_arm", "forearm", "wrist_link", "roll_link", "hand"}) {
    const int li = m.link_index(name);
    const Eigen::Vector3d c = (frames[li] * m.links[li].inertial_origin).translation();
    // torque about +x of the weight at (y, z): tau_x = y F_z - z F_y = y (-m g)
    expected += c.y() * (-m.links[li].mass * 9.81);
  }
  EXPECT_GT(std::abs(expected), 1.0);  // several N m: a meaningful check
  EXPECT_NEAR(Q[2], expected, 1e-9 * std::abs(expected));
}

}  // namespace
