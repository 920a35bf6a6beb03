// Levenberg-Marquardt: push-through form == textbook form; on a fixed regression problem the
// online LM lowers the cost monotonically and needs several times fewer samples than steepest
// descent to reach the same cost. The diagonal damped solve equals the Cholesky solve bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "control/networks/lm_step.hpp"
#include "control/networks/rbf_network.hpp"

using namespace armbench::control;

TEST(LmStep, PushThroughEqualsTextbookOnRandomJacobians) {
  // The textbook P x P system has condition number about |J|^2 / mu, so in double precision it
  // is itself only accurate to ~1e-16 |J|^2 / mu. Both forms are compared (a) with each other
  // for mu >= 1e-2 (paper: mu_0 = 0.01), and (b) the push-through form with the textbook form
  // solved in long double for mu down to 1e-6.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 16; ++trial) {
    const Eigen::Index n = 5, p = trial < 6 ? 640 : 37;
    Eigen::MatrixXd J(n, p);
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < J.size(); ++i) J.data()[i] = g(rng);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = g(rng);
    const double mu_well = std::pow(10.0, std::uniform_real_distribution<double>(-2.0, 2.0)(rng));
    const Eigen::VectorXd a = lm_step_textbook(J, v, mu_well);
    const Eigen::VectorXd b = lm_step_push_through(J, v, mu_well);
    EXPECT_LT((a - b).norm(), 1e-10 * a.norm()) << "trial " << trial << " mu " << mu_well;

    if (p > 100) continue;  // long double 640 x 640 solves are slow; the small case covers (b)
    const double mu_any = std::pow(10.0, std::uniform_real_distribution<double>(-6.0, 2.0)(rng));
    using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
    const MatL JL = J.cast<long double>();
    MatL H = JL.transpose() * JL;
    H.diagonal().array() += static_cast<long double>(mu_any);
    const Eigen::Matrix<long double, Eigen::Dynamic, 1> ref = -H.ldlt().solve(JL.transpose() * v.cast<long double>());
    const Eigen::VectorXd c = lm_step_push_through(J, v, mu_any);
    EXPECT_LT((c.cast<long double>() - ref).norm(), 1e-10L * ref.norm()) << "trial " << trial << " mu " << mu_any;
  }
}

namespace {

constexpr std::size_t kInputs = 10, kOutputs = 5;

RbfnParams regression_params() {
  RbfnParams p;
  p.initial_centre = 0.0;
  p.initial_centre_spread = 1.0;
  p.initial_width = 1.0;
  p.initial_weight = 0.0;
  p.output_bound = 2.0;
  return p;
}

void stream_input(std::size_t k, std::size_t period, double* x) {
  const double t = 2.0 * std::numbers::pi * static_cast<double>(k % period) / static_cast<double>(period);
  for (std::size_t m = 0; m < kInputs; ++m)
    x[m] = std::sin(t * (1.0 + static_cast<double>(m % 3)) + static_cast<double>(m));
}
void target_of(const double* x, double* T) {
  for (std::size_t j = 0; j < kOutputs; ++j)
    T[j] = 0.8 * std::sin(x[j] + 0.5 * x[(j + 1) % kInputs]) * std::cos(0.5 * x[j + 5]);
}

/// The fixed regression problem: one input X with its target T (what the controller faces at
/// each sample). Returns the number of updates until 1/2 |T - u|^2 <= goal (or budget).
template <class Step>
std::size_t updates_to_fit(double goal, std::size_t budget, Step step, std::vector<double>* costs = nullptr) {
  NetworkState learned;
  RbfNetwork net(kInputs, kOutputs, regression_params(), learned);
  double x[kInputs], T[kOutputs], e[kOutputs];
  stream_input(17, 100, x);
  target_of(x, T);
  for (std::size_t n = 0; n < budget; ++n) {
    const auto u = net.evaluate(std::span<const double>(x, kInputs));
    double c = 0;
    for (std::size_t j = 0; j < kOutputs; ++j) {
      e[j] = T[j] - u[j];
      c += 0.5 * e[j] * e[j];
    }
    if (costs) costs->push_back(c);
    if (c <= goal) return n;
    step(net, std::span<const double>(e, kOutputs));
  }
  return budget;
}

}  // namespace

TEST(LmStep, OnlineLmLowersTheCostMonotonicallyOnAFixedRegressionProblem) {
  std::vector<double> costs;
  const std::size_t n = updates_to_fit(
      1e-20, 50, [](RbfNetwork& net, std::span<const double> e) { net.train_lm(e); }, &costs);
  for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LE(costs[i], costs[i - 1]) << "update " << i;
  EXPECT_LT(costs.back(), 1e-16);
  EXPECT_LT(n, 50u);
}

TEST(LmStep, EveryAcceptedOnlineStepLowersTheSampleCost) {
  NetworkState learned;
  RbfNetwork net(kInputs, kOutputs, regression_params(), learned);
  std::size_t accepted = 0;
  double x[kInputs], T[kOutputs], e[kOutputs];
  for (std::size_t k = 0; k < 2000; ++k) {
    stream_input(k, 400, x);
    target_of(x, T);
    const auto u = net.evaluate(std::span<const double>(x, kInputs));
    for (std::size_t j = 0; j < kOutputs; ++j) e[j] = T[j] - u[j];
    const LmOutcome out = net.train_lm(std::span<const double>(e, kOutputs));
    if (out.accepted) {
      ++accepted;
      EXPECT_LT(out.cost_after, out.cost_before);
      // The outcome's cost is the true cost at that sample after the step.
      const auto u2 = net.evaluate(std::span<const double>(x, kInputs));
      double c = 0;
      for (std::size_t j = 0; j < kOutputs; ++j) c += 0.5 * (T[j] - u2[j]) * (T[j] - u2[j]);
      EXPECT_NEAR(c, out.cost_after, 1e-14 + 1e-9 * c);
    }
    EXPECT_GE(net.mu(), 1e-6);
    EXPECT_LE(net.mu(), 1e6);
  }
  EXPECT_GT(accepted, 1500u);
}

TEST(LmStep, NeedsSeveralTimesFewerUpdatesThanSteepestDescent) {
  const double goal = 1e-8;
  const std::size_t budget = 100000;
  const std::size_t lm =
      updates_to_fit(goal, budget, [](RbfNetwork& net, std::span<const double> e) { net.train_lm(e); });
  ASSERT_LT(lm, budget);
  std::size_t best_sd = budget;
  double best_rate = 0;
  for (double rate : {0.1, 0.3, 1.0, 3.0, 10.0}) {
    const std::size_t sd = updates_to_fit(
        goal, budget, [rate](RbfNetwork& net, std::span<const double> e) { net.train_steepest_descent(e, rate); });
    if (sd < best_sd) {
      best_sd = sd;
      best_rate = rate;
    }
  }
  const double factor = static_cast<double>(best_sd) / static_cast<double>(lm);
  std::printf(
      "[ LM vs SD ] fixed sample, cost goal %.0e: LM %zu updates, best steepest descent %zu (rate %.3g): "
      "factor %.1f\n",
      goal, lm, best_sd, best_rate, factor);
  RecordProperty("lm_updates", static_cast<int>(lm));
  RecordProperty("sd_updates", static_cast<int>(best_sd));
  EXPECT_GE(factor, 3.0);
}

TEST(LmStep, StreamingLmTracksWithinTheFirstWindows) {
  // A slowly moving input stream (like X(k) at 200 Hz): the a-priori cost (before each update)
  // averaged over windows of 100 samples. Reported next to steepest descent: on this stream
  // well-tuned steepest descent is about as fast (see README), so only LM's own property is
  // asserted: it tracks after a couple of windows without any rate tuning.
  auto windows_to = [](double goal, auto step) {
    NetworkState learned;
    RbfNetwork net(kInputs, kOutputs, regression_params(), learned);
    double x[kInputs], T[kOutputs], e[kOutputs], window = 0;
    for (std::size_t k = 0; k < 20000; ++k) {
      stream_input(k, 400, x);
      target_of(x, T);
      const auto u = net.evaluate(std::span<const double>(x, kInputs));
      for (std::size_t j = 0; j < kOutputs; ++j) {
        e[j] = T[j] - u[j];
        window += 0.5 * e[j] * e[j];
      }
      if ((k + 1) % 100 == 0) {
        if (window / 100 < goal) return (k + 1) / 100;
        window = 0;
      }
      step(net, std::span<const double>(e, kOutputs));
    }
    return std::size_t{200};
  };
  const std::size_t lm = windows_to(1e-3, [](RbfNetwork& n, std::span<const double> e) { n.train_lm(e); });
  std::size_t sd_best = 200;
  for (double rate : {0.3, 1.0, 2.0})
    sd_best = std::min(sd_best, windows_to(1e-3, [rate](RbfNetwork& n, std::span<const double> e) {
                         n.train_steepest_descent(e, rate);
                       }));
  std::printf("[ LM vs SD ] stream, windowed a-priori cost < 1e-3: LM after %zu windows, best SD after %zu\n", lm,
              sd_best);
  EXPECT_LE(lm, 2u);
}

TEST(LmStep, DiagonalSolveIsTheCholeskySolveBitForBit) {
  // solve_damped's diagonal form (rbfn.train weights) must give exactly what Eigen's LLT gives on
  // the same diagonal matrix, so that results stay byte-identical; also where it fails.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-12.0, 6.0), sign(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Index n = 1 + trial % kMaxNetworkOutputs;
    SmallMatrix A = SmallMatrix::Zero(n, n);
    SmallVector rhs(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      A(j, j) = trial % 97 == 0 && j == 0 ? -1e-3 : std::pow(10.0, exponent(rng));  // some not positive
      rhs[j] = sign(rng) * std::pow(10.0, exponent(rng));
    }
    const double mu = trial % 5 == 0 ? 0.0 : std::pow(10.0, exponent(rng));
    SmallVector y_llt, y_diag;
    const bool ok_llt = solve_damped(A, mu, rhs, false, y_llt);
    const bool ok_diag = solve_damped(A, mu, rhs, true, y_diag);
    ASSERT_EQ(ok_llt, ok_diag) << "trial " << trial;
    if (!ok_llt) continue;
    for (Eigen::Index j = 0; j < n; ++j)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(y_llt[j]), std::bit_cast<std::uint64_t>(y_diag[j]))
          << "trial " << trial << " j " << j << ": " << y_llt[j] << " vs " << y_diag[j];
  }
}
