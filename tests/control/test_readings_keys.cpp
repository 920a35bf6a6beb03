// The keys of the paper's open readings (docs/readings.md) do what their schema rows say:
// the RBFN's input units, residual, trained parameters and output layer (R6-R9), and the SOFC's
// learning signal (R3).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "control/compensators/rbfn_compensator.hpp"
#include "control/fuzzy/fuzzy_law.hpp"
#include "control/fuzzy/sofc_learning.hpp"
#include "control/networks/rbf_network.hpp"

using namespace armbench::control;

namespace {

constexpr std::size_t kP = 2;  // J1 (slide, mm) and J2 (waist, deg)

RbfnParams small_network() {
  RbfnParams p;
  p.hidden = 6;
  p.initial_centre = 0.0;
  p.initial_centre_spread = 0.5;
  p.initial_width = 1.0;
  return p;
}

// The sample's spans refer to the arrays: keep them alive while the sample is used.
CompensatorSample sample(const std::array<double, kP>& r, const std::array<double, kP>& e,
                         const std::array<double, kP>& ec) {
  return {r, e, ec};
}

}  // namespace

TEST(RbfnReadings, SiInputUnitsFeedTheNetworkMetresAndRadians) {
  RbfnParams p = small_network();
  p.input_units = RbfnInputUnits::Si;
  NetworkState lc, ln;
  RbfnCompensator c(kP, p, {1, 1, 1, 1}, {0, 0, 0, 0}, {}, 1.0, lc);
  RbfNetwork net(2 * kP, kP, p, ln);
  const std::array<double, kP> r = {250.0, 30.0}, e = {2.0, 0.5}, ec = {0.0, 0.0};
  std::array<double, kP> u{};
  c.evaluate(sample(r, e, ec), u);
  const double rad = std::numbers::pi / 180.0;
  const std::array<double, 2 * kP> x = {0.25, 0.002, 30.0 * rad, 0.5 * rad};
  const auto un = net.evaluate(x);
  for (std::size_t j = 0; j < kP; ++j) EXPECT_DOUBLE_EQ(u[j], un[j]);
}

TEST(RbfnReadings, FuzzyResidualIsTheSaturatedScaledError) {
  // beta^1 = 100 /mm on J1: e = 0.01 mm and e = 5 mm both give the residual +1 (the universe's
  // end), so the network learns exactly the same from them; J2 (beta 10, e 0.05 deg) is linear.
  RbfnParams p = small_network();
  p.residual = RbfnResidual::Fuzzy;
  const std::vector<double> beta = {100.0, 10.0};
  NetworkState small, large;
  RbfnCompensator a(kP, p, {1, 1, 1, 1}, {0, 0, 0, 0}, beta, 1.0, small);
  RbfnCompensator b(kP, p, {1, 1, 1, 1}, {0, 0, 0, 0}, beta, 1.0, large);
  std::array<double, kP> u{};
  const std::array<double, kP> r = {0.3, 0.2}, ec = {0.0, 0.0}, e_small = {0.01, 0.05}, e_large = {5.0, 0.05};
  const auto sa = sample(r, e_small, ec), sb = sample(r, e_large, ec);
  a.evaluate(sa, u);
  ASSERT_TRUE(a.learn(sa));
  b.evaluate(sa, u);  // same input X: only the residual differs below
  ASSERT_TRUE(b.learn(CompensatorSample{sa.reference, sb.error, sa.error_change}));
  EXPECT_TRUE(small.theta == large.theta);
  // The unsaturated reading learns differently from the two errors.
  p.residual = RbfnResidual::FuzzyLinear;
  NetworkState la, lb;
  RbfnCompensator c(kP, p, {1, 1, 1, 1}, {0, 0, 0, 0}, beta, 1.0, la),
      d(kP, p, {1, 1, 1, 1}, {0, 0, 0, 0}, beta, 1.0, lb);
  c.evaluate(sa, u);
  ASSERT_TRUE(c.learn(sa));
  d.evaluate(sa, u);
  ASSERT_TRUE(d.learn(CompensatorSample{sa.reference, sb.error, sa.error_change}));
  EXPECT_FALSE(la.theta == lb.theta);
}

TEST(RbfnReadings, TrainingOnlyTheWeightsKeepsCentresAndWidths) {
  RbfnParams p = small_network();
  p.train = RbfnTrain::Weights;
  NetworkState learned;
  RbfNetwork net(3, 2, p, learned);
  const Eigen::VectorXd initial = learned.theta;
  const std::size_t weights = p.hidden * 2;
  const std::array<double, 3> x = {0.2, -0.1, 0.4};
  const std::array<double, 2> e = {0.3, -0.2};
  for (int k = 0; k < 20; ++k) {
    net.evaluate(x);
    net.train_lm(e);
  }
  const auto P = learned.theta.size();
  const auto w = static_cast<Eigen::Index>(weights);
  EXPECT_GT((learned.theta.head(w) - initial.head(w)).norm(), 1e-3);
  EXPECT_TRUE(learned.theta.tail(P - w) == initial.tail(P - w));
  // The step is still an LM step of the restricted problem: the residual model's cost falls.
  net.evaluate(x);
  EXPECT_TRUE(net.train_lm(e).accepted);
}

TEST(RbfnReadings, LinearOutputLayerIsEquationThreeUnbounded) {
  RbfnParams p = small_network();
  p.output_layer = RbfnOutputLayer::Linear;
  p.initial_centre_spread = 0.0;
  p.initial_weight = 1.0;  // O_j = 6 h at the centre: beyond the tanh layer's bound of 2 V
  NetworkState learned;
  RbfNetwork net(2, 1, p, learned);
  const std::array<double, 2> x = {0.0, 0.0};
  EXPECT_DOUBLE_EQ(net.evaluate(x)[0], 6.0);
  p.output_layer = RbfnOutputLayer::Tanh;
  NetworkState bounded;
  RbfNetwork tanh_net(2, 1, p, bounded);
  EXPECT_NEAR(tanh_net.evaluate(x)[0], 2.0 * std::tanh(3.0), 1e-12);
}

TEST(SofcReadings, LearningSignalPerReading) {
  // e = 0.05 mm on a joint with beta^1 = 100: E saturates at 1 (saturated), is 5 (scaled), or
  // 0.05 (raw). ec = 0. The single rule fired at (E, EC) = (L, 0) learns gamma (1 - varsigma) x.
  const FuzzyLaw law(FuzzyGains{100.0, 1.0, 0.5}, 1.0, 1.0, -10.0, 10.0);
  const FuzzyStep s = law.step(zero_table(), 0.05, 0.0, 0.0);
  ASSERT_DOUBLE_EQ(s.E, 1.0);
  const std::array<std::pair<SofcSignal, double>, 3> cases = {
      {{SofcSignal::Saturated, 1.0}, {SofcSignal::Scaled, 5.0}, {SofcSignal::Raw, 0.05}}};
  for (const auto& [signal, x] : cases) {
    const SofcLearning learning({SofcGains{0.1, 0.5}}, 1.0, 100.0, 0, signal);
    std::vector<RuleFiring> history(learning.history_size());
    RuleTable table = zero_table();
    learning.learn(0, s, 0, history, table);
    double sum = 0.0;
    for (const auto& row : table)
      for (double v : row) sum += v;
    EXPECT_NEAR(sum, 0.1 * 0.5 * x, 1e-12) << static_cast<int>(signal);
  }
}
