// Joint-space cubic trajectories through via points and the rest-to-rest cubic profile.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "trajectory/cubic_via_path.hpp"
#include "trajectory/sampled_trajectory.hpp"
#include "trajectory/trajectory_error.hpp"

namespace at = armbench::trajectory;

namespace {

// Five points on a sine, as in the paper's Case 1 (two joints, different amplitudes), at uneven
// times so the spline system is not symmetric.
at::CubicViaPath sine_vias(at::ViaVelocityRule rule) {
  std::vector<double> t = {0.0, 1.0, 2.2, 3.0, 4.5};
  std::vector<Eigen::VectorXd> p;
  for (double ti : t) {
    Eigen::VectorXd v(2);
    v << 30.0 * std::sin(2.0 * std::numbers::pi * ti / 4.5), -10.0 + 5.0 * ti;
    p.push_back(v);
  }
  return at::CubicViaPath(t, p, rule);
}

constexpr double kEps = 1e-7;

}  // namespace

class CubicViaPathRules : public ::testing::TestWithParam<at::ViaVelocityRule> {};

TEST_P(CubicViaPathRules, PassesThroughEveryViaPoint) {
  const at::CubicViaPath path = sine_vias(GetParam());
  for (std::size_t i = 0; i < path.times().size(); ++i)
    EXPECT_LT((path.position(path.times()[i]) - path.points()[i]).norm(), 1e-12) << "via " << i;
}

TEST_P(CubicViaPathRules, VelocityIsContinuousAtInteriorVias) {
  const at::CubicViaPath path = sine_vias(GetParam());
  for (std::size_t i = 1; i + 1 < path.times().size(); ++i) {
    const double ti = path.times()[i];
    const Eigen::VectorXd left = path.velocity(ti - kEps), right = path.velocity(ti + kEps);
    EXPECT_LT((left - right).norm(), 1e-4) << "via " << i;
    EXPECT_LT((path.velocity(ti) - path.via_velocities()[i]).norm(), 1e-12);
  }
}

TEST_P(CubicViaPathRules, StartsAndEndsAtRestAndHoldsOutsideItsInterval) {
  const at::CubicViaPath path = sine_vias(GetParam());
  EXPECT_LT(path.velocity(path.start_time() + kEps).norm(), 1e-4);
  EXPECT_LT(path.velocity(path.end_time() - kEps).norm(), 1e-4);
  EXPECT_EQ(path.velocity(path.end_time() + 1.0).norm(), 0.0);
  EXPECT_LT((path.position(-3.0) - path.points().front()).norm(), 1e-12);
  EXPECT_LT((path.position(path.end_time() + 3.0) - path.points().back()).norm(), 1e-12);
}

TEST_P(CubicViaPathRules, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  const at::CubicViaPath path = sine_vias(GetParam());
  const double h = 1e-5;
  for (double t = 0.013; t < path.end_time(); t += 0.0917) {
    const Eigen::VectorXd fd_v = (path.position(t + h) - path.position(t - h)) / (2 * h);
    const Eigen::VectorXd fd_a = (path.velocity(t + h) - path.velocity(t - h)) / (2 * h);
    EXPECT_LT((path.velocity(t) - fd_v).norm(), 1e-6) << "t = " << t;
    EXPECT_LT((path.acceleration(t) - fd_a).norm(), 1e-4) << "t = " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(BothRules, CubicViaPathRules,
                         ::testing::Values(at::ViaVelocityRule::Spline, at::ViaVelocityRule::Heuristic),
                         [](const ::testing::TestParamInfo<at::ViaVelocityRule>& info) {
                           return info.param == at::ViaVelocityRule::Spline ? "Spline" : "Heuristic";
                         });

TEST(CubicViaPath, SplineAccelerationIsContinuousToo) {
  const at::CubicViaPath path = sine_vias(at::ViaVelocityRule::Spline);
  for (std::size_t i = 1; i + 1 < path.times().size(); ++i) {
    const double ti = path.times()[i];
    EXPECT_LT((path.acceleration(ti - kEps) - path.acceleration(ti + kEps)).norm(), 1e-3) << "via " << i;
  }
}

TEST(CubicViaPath, HeuristicStopsAtExtremaAndAveragesSlopesElsewhere) {
  const at::CubicViaPath path = sine_vias(at::ViaVelocityRule::Heuristic);
  // Dimension 0: the sine rises to via 1 (t = 1.0, near the crest) and falls after it -> 0.
  EXPECT_EQ(path.via_velocities()[1][0], 0.0);
  // Dimension 1 is linear in t (slope 5): the average of equal slopes is the slope itself.
  for (std::size_t i = 1; i + 1 < path.times().size(); ++i) EXPECT_NEAR(path.via_velocities()[i][1], 5.0, 1e-12);
}

TEST(CubicViaPath, SplineVelocitiesSolveTheTridiagonalSystem) {
  // The Thomas-algorithm solution against an independent dense solve of the same equations.
  const at::CubicViaPath path = sine_vias(at::ViaVelocityRule::Spline);
  const auto& t = path.times();
  const auto& p = path.points();
  const int m = static_cast<int>(t.size()) - 2;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd b(m, 2);
  for (int k = 0; k < m; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) + 1;
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    if (k > 0) a(k, k - 1) = 1.0 / h0;
    a(k, k) = 2.0 * (1.0 / h0 + 1.0 / h1);
    if (k + 1 < m) a(k, k + 1) = 1.0 / h1;
    b.row(k) = (3.0 * ((p[i] - p[i - 1]) / (h0 * h0) + (p[i + 1] - p[i]) / (h1 * h1))).transpose();
  }
  const Eigen::MatrixXd v = a.fullPivLu().solve(b);
  for (int k = 0; k < m; ++k)
    EXPECT_LT((path.via_velocities()[static_cast<std::size_t>(k) + 1] - v.row(k).transpose()).norm(), 1e-12);
}

TEST(CubicPointToPoint, IsTheRestToRestCubic) {
  Eigen::VectorXd a(2), b(2);
  a << -430.0, 60.83;
  b << 200.0, 0.0;
  const at::CubicViaPath path = at::cubic_point_to_point(a, b, 0.5, 2.5);
  for (double tau = 0.0; tau <= 1.0; tau += 0.05) {
    const double s = 3 * tau * tau - 2 * tau * tau * tau;
    EXPECT_LT((path.position(0.5 + 2.5 * tau) - (a + s * (b - a))).norm(), 1e-10) << "tau " << tau;
  }
  // Peak speed 1.5 * distance / duration at mid-time.
  EXPECT_NEAR(path.velocity(0.5 + 1.25)[0], 1.5 * 630.0 / 2.5, 1e-9);
}

TEST(CubicViaPath, BadInputIsAnError) {
  Eigen::VectorXd p1 = Eigen::VectorXd::Zero(2), p3 = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(at::CubicViaPath({0.0}, {p1}), at::TrajectoryError);
  EXPECT_THROW(at::CubicViaPath({0.0, 1.0}, {p1}), at::TrajectoryError);
  EXPECT_THROW(at::CubicViaPath({0.0, 1.0}, {p1, p3}), at::TrajectoryError);
  EXPECT_THROW(at::CubicViaPath({0.0, 1.0, 1.0}, {p1, p1, p1}), at::TrajectoryError);
  EXPECT_THROW(at::CubicViaPath({0.0, NAN}, {p1, p1}), at::TrajectoryError);
  Eigen::VectorXd bad = p1;
  bad[1] = INFINITY;
  EXPECT_THROW(at::CubicViaPath({0.0, 1.0}, {p1, bad}), at::TrajectoryError);
  EXPECT_THROW(at::cubic_point_to_point(p1, p1, 0.0, 0.0), at::TrajectoryError);
  try {
    at::CubicViaPath({0.0, 2.0, 1.5}, {p1, p1, p1});
    FAIL();
  } catch (const at::TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("t[2] = 1.5"), std::string::npos) << e.what();
  }
}

TEST(Sampling, TableCoversTheDurationAtTheRateFromTheIntegerIndex) {
  const at::CubicViaPath path = sine_vias(at::ViaVelocityRule::Spline);
  const at::SampledTrajectory s = at::sample(path, 200.0, 5.0);
  ASSERT_EQ(s.t.size(), 1001u);
  ASSERT_EQ(s.values.rows(), 1001);
  ASSERT_EQ(s.values.cols(), 2);
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    EXPECT_EQ(s.t[k], static_cast<double>(k) / 200.0);
    EXPECT_EQ((s.values.row(static_cast<Eigen::Index>(k)).transpose() - path.position(s.t[k])).norm(), 0.0);
  }
  // Via at t = 2.2 s is sample 440.
  EXPECT_LT((s.values.row(440).transpose() - path.points()[2]).norm(), 1e-12);
  // After the last via (4.5 s) the table holds the last point.
  EXPECT_LT((s.values.row(1000).transpose() - path.points().back()).norm(), 1e-12);
  EXPECT_THROW(at::sample(path, 0.0, 1.0), at::TrajectoryError);
  EXPECT_THROW(at::sample(path, 200.0, -1.0), at::TrajectoryError);
}
