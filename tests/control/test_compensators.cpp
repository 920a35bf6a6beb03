// The compensators behind the one interface of eq. (17): each one's u_R is exactly its part
// evaluated on the inputs the interface names (reference, e, ec of the fuzzy joints).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "control/compensators/coupling_compensator.hpp"
#include "control/compensators/pid_compensator.hpp"
#include "control/compensators/rbfn_compensator.hpp"

using namespace armbench::control;

namespace {
constexpr std::size_t kP = 3;

/// Sample k of a smooth deterministic stream over kP joints: reference, error, error change.
struct Stream {
  std::array<double, kP> r{}, e{}, ec{}, e_prev{};
  CompensatorSample at(int k) {
    for (std::size_t i = 0; i < kP; ++i) {
      r[i] = 10.0 * std::sin(0.01 * k + static_cast<double>(i));
      e[i] = 0.3 * std::sin(0.07 * k + 2.0 * static_cast<double>(i));
      ec[i] = k == 0 ? 0.0 : e[i] - e_prev[i];
      e_prev[i] = e[i];
    }
    return {r, e, ec};
  }
};
}  // namespace

TEST(PidCompensator, IsThePidLawOfEachJointOnItsError) {
  std::vector<PidLaw> laws;
  for (std::size_t i = 0; i < kP; ++i)
    laws.emplace_back(PidGains{1.0 + static_cast<double>(i), 4.0, 0.02, 0.01, 5.0}, 0.005);
  PidCompensator c(laws, -10.0, 10.0);
  std::array<PidState, kP> ref{};
  Stream s;
  std::array<double, kP> u{};
  for (int k = 0; k < 200; ++k) {
    const CompensatorSample in = s.at(k);
    c.evaluate(in, u);
    EXPECT_TRUE(c.learn(in));
    for (std::size_t i = 0; i < kP; ++i) ASSERT_EQ(u[i], laws[i].update(ref[i], in.error[i], -10.0, 10.0)) << k;
  }
  // A new cycle clears the integrators and the derivative: the output is a fresh law's.
  c.reset_cycle();
  const CompensatorSample in = s.at(0);
  c.evaluate(in, u);
  for (std::size_t i = 0; i < kP; ++i) {
    PidState fresh;
    EXPECT_EQ(u[i], laws[i].update(fresh, in.error[i], -10.0, 10.0));
  }
}

TEST(RbfnCompensator, EvaluatesTheRbfnAtTheMappedInputAndTrainsOnTheErrors) {
  RbfnParams p;
  p.hidden = 8;
  p.initial_centre = 0.0;
  p.initial_centre_spread = 1.0;
  p.initial_width = 2.0;
  const std::vector<double> scale = {0.1, 10.0, 0.1, 10.0, 0.1, 10.0}, offset = {1, 0, 2, 0, 3, 0};
  NetworkState learned_c, learned_n;
  RbfnCompensator c(kP, p, scale, offset, {}, 1.0, learned_c);
  RbfNetwork net(2 * kP, kP, p, learned_n);
  const Eigen::VectorXd initial = learned_c.theta;
  Stream s;
  std::array<double, kP> u{};
  std::array<double, 2 * kP> x{};
  for (int k = 0; k < 100; ++k) {
    const CompensatorSample in = s.at(k);
    c.evaluate(in, u);
    for (std::size_t i = 0; i < kP; ++i) {  // X = [theta_r1, e1, ...], x_m = scale_m (X_m - offset_m)
      x[2 * i] = scale[2 * i] * (in.reference[i] - offset[2 * i]);
      x[2 * i + 1] = scale[2 * i + 1] * (in.error[i] - offset[2 * i + 1]);
    }
    const auto un = net.evaluate(x);
    for (std::size_t i = 0; i < kP; ++i) ASSERT_EQ(u[i], un[i]) << k;
    EXPECT_TRUE(c.learn(in));
    net.train_lm(in.error);
    ASSERT_EQ(learned_c.mu, learned_n.mu);
    ASSERT_TRUE(learned_c.theta == learned_n.theta) << k;
  }
  EXPECT_GT((learned_c.theta - initial).norm(), 0.0) << "the compensator learned nothing";
}

TEST(CouplingCompensator, EvaluatesTheNetworkOnScaledErrorsAndErrorChanges) {
  // ec' = ec_factor ec: here 1 / T of a 200 Hz controller, the per-second reading.
  HfncParams p;
  p.hidden = 6;
  p.input_scale = 0.02;
  const double ec_factor = 200.0;
  NetworkState learned_c, learned_n;
  CouplingCompensator c(kP, p, ec_factor, learned_c);
  CouplingNetwork net(2 * kP, kP, p, learned_n);
  Stream s;
  std::array<double, kP> u{};
  std::array<double, 2 * kP> x{};
  for (int k = 0; k < 100; ++k) {
    const CompensatorSample in = s.at(k);
    c.evaluate(in, u);
    for (std::size_t i = 0; i < kP; ++i) {
      x[2 * i] = p.input_scale * in.error[i];
      x[2 * i + 1] = p.input_scale * (ec_factor * in.error_change[i]);
    }
    const auto un = net.evaluate(x);
    for (std::size_t i = 0; i < kP; ++i) ASSERT_EQ(u[i], un[i]) << k;
    EXPECT_TRUE(c.learn(in));
    net.train(in.error);
    ASSERT_TRUE(learned_c.theta == learned_n.theta) << k;
  }
}
