// Actuators removed, no friction: the elbow swinging alone (every other joint locked, so the
// forearm + wrist + hand form one rigid physical pendulum) against the analytic small-angle period
// 2 pi sqrt(I_O / (m g d)) and against energy conservation. I_O and m d come from the URDF model
// (link frames, masses, inertias), independently of Bullet.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "plant/multibody_world.hpp"
#include "plant_test_util.hpp"

namespace {
using namespace armbench;
constexpr std::size_t kElbow = 3;
constexpr double kG = 9.81;

struct Pendulum {
  double inertia_about_axis = 0.0;  // kg m^2
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // sum m (c - o), world, at q
  Eigen::Vector3d axis_point, axis;
};

// Mass properties of every link distal to the elbow, at configuration q (world frame).
Pendulum pendulum_at(const model::RobotModel& m, const std::array<double, kNumJoints>& q) {
  const auto frames = model::link_frames(m, q);
  const auto& elbow = m.actuated_joint(kElbow);
  const Eigen::Isometry3d joint_frame = frames[elbow.child_link_index];
  Pendulum p;
  p.axis_point = joint_frame.translation();
  p.axis = joint_frame.linear() * elbow.axis;
  for (std::size_t li = static_cast<std::size_t>(elbow.child_link_index); li < m.links.size(); ++li) {
    const auto& l = m.links[li];
    if (l.mass <= 0) continue;
    const Eigen::Isometry3d com = frames[li] * l.inertial_origin;
    const Eigen::Matrix3d Iw = com.linear() * l.inertia * com.linear().transpose();
    const Eigen::Vector3d r = com.translation() - p.axis_point;
    const Eigen::Vector3d r_perp = r - p.axis * p.axis.dot(r);
    p.inertia_about_axis += p.axis.dot(Iw * p.axis) + l.mass * r_perp.squaredNorm();
    p.mass += l.mass;
    p.first_moment += l.mass * r;
  }
  return p;
}

double potential(const model::RobotModel& m, const std::array<double, kNumJoints>& q) {
  const auto frames = model::link_frames(m, q);
  double v = 0.0;
  for (std::size_t li = 0; li < m.links.size(); ++li)
    v += m.links[li].mass * kG * (frames[li] * m.links[li].inertial_origin).translation().z();
  return v;
}

plant::MultibodyWorld make_world() {
  plant::MultibodyOptions opt;
  opt.joint_limits = false;  // the forearm hangs down at q4 = +90 deg, beyond the elbow's range
  for (std::size_t i = 0; i < kNumJoints; ++i) opt.locked[i] = i != kElbow;
  return plant::MultibodyWorld(plant_test::rvm1(), opt);
}

const double kHanging = std::numbers::pi / 2;  // forearm pointing straight down

TEST(Pendulum, HangingPoseIsTheEquilibrium) {
  const auto& m = plant_test::rvm1();
  const auto p = pendulum_at(m, {0, 0, 0, kHanging, 0, 0});
  // COM directly below the axis: no horizontal moment arm.
  EXPECT_LT(std::hypot(p.first_moment.x(), p.first_moment.y()), 1e-12);
  EXPECT_LT(p.first_moment.z(), 0.0);
}

TEST(Pendulum, SmallAngleSwingMatchesTheAnalyticPeriod) {
  const auto& m = plant_test::rvm1();
  const auto p = pendulum_at(m, {0, 0, 0, kHanging, 0, 0});
  const double md = p.first_moment.norm();
  const double period = 2 * std::numbers::pi * std::sqrt(p.inertia_about_axis / (md * kG));

  auto world = make_world();
  const double amplitude = 2.0 * std::numbers::pi / 180;
  world.set_state({0, 0, 0, kHanging + amplitude, 0, 0}, {});
  const double dt = 5e-4;
  std::vector<double> crossings;  // upward zero crossings of q - q_eq, linearly interpolated
  double prev = world.q(kElbow) - kHanging;
  for (int k = 1; k <= static_cast<int>(10.0 / dt); ++k) {
    world.step(dt);
    const double x = world.q(kElbow) - kHanging;
    if (prev < 0.0 && x >= 0.0) crossings.push_back((k - 1 + prev / (prev - x)) * dt);
    prev = x;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  RecordProperty("analytic_period_s", std::to_string(period));
  RecordProperty("measured_period_s", std::to_string(measured));
  EXPECT_NEAR(measured / period, 1.0, 0.01) << "analytic " << period << " s, measured " << measured << " s";
}

// Bullet integrates with symplectic Euler: the energy error oscillates with a bound of about
// omega dt / 2 of the swing energy instead of drifting. So: at dt = 1e-4 s every sample is within
// 0.1 %; at the default 5e-4 s the samples stray by ~0.18 % (measured) but the one-second mean
// does not drift.
struct EnergyRun {
  double max_deviation;  // max |E - E0| / swing energy
  double drift;          // |mean E over the last second - mean over the first| / swing energy
};

EnergyRun swing_energy(double dt) {
  const auto& m = plant_test::rvm1();
  auto world = make_world();
  const double amplitude = 30.0 * std::numbers::pi / 180;  // a real swing, not a twitch
  world.set_state({0, 0, 0, kHanging + amplitude, 0, 0}, {});
  const double e_eq = potential(m, {0, 0, 0, kHanging, 0, 0});
  auto energy = [&]() {
    const std::array<double, kNumJoints> q{0, 0, 0, world.q(kElbow), 0, 0};
    const double qd = world.qd(kElbow);
    return 0.5 * pendulum_at(m, q).inertia_about_axis * qd * qd + potential(m, q);
  };
  const double e0 = energy();
  const double swing = e0 - e_eq;  // the oscillation's energy: the meaningful scale
  EXPECT_GT(swing, 0.1);
  const int n = static_cast<int>(std::lround(10.0 / dt)), per_second = static_cast<int>(std::lround(1.0 / dt));
  double worst = 0.0, first = 0.0, last = 0.0;
  for (int k = 1; k <= n; ++k) {
    world.step(dt);
    const double e = energy();
    worst = std::max(worst, std::abs(e - e0));
    if (k <= per_second) first += e / per_second;
    if (k > n - per_second) last += e / per_second;
  }
  return {worst / swing, std::abs(last - first) / swing};
}

TEST(Pendulum, EnergyIsConservedOverTenSeconds) {
  const auto fine = swing_energy(1e-4);
  RecordProperty("max_relative_energy_error_dt_1e-4", std::to_string(fine.max_deviation));
  EXPECT_LT(fine.max_deviation, 1e-3);
  EXPECT_LT(fine.drift, 1e-3);
  const auto standard = swing_energy(5e-4);
  RecordProperty("max_relative_energy_error_dt_5e-4", std::to_string(standard.max_deviation));
  RecordProperty("relative_energy_drift_dt_5e-4", std::to_string(standard.drift));
  EXPECT_LT(standard.drift, 1e-3);
  EXPECT_LT(standard.max_deviation, 5e-3);
}

}  // namespace
