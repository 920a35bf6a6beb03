// RBFN (eq. 3) with bounded output: analytic Jacobian vs central differences, the structured
// LM step vs the textbook form on the network's own Jacobian, widths kept positive, and the
// weights-only step's diagonal Gram and fused candidate pass.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "control/networks/lm_step.hpp"
#include "control/networks/rbf_network.hpp"
#include "network_jacobian_check.hpp"

using namespace armbench::control;

namespace {

RbfnParams spread_params() {
  RbfnParams p;
  p.hidden = 40;
  p.initial_centre = 0.5;
  p.initial_centre_spread = 1.0;
  p.initial_width = 1.2;
  p.initial_weight = 0.2;
  p.output_bound = 2.0;
  return p;
}

RbfnParams weights_only_params() {
  RbfnParams p = spread_params();
  p.train = RbfnTrain::Weights;  // reading R8, as in the case files
  return p;
}

std::vector<double> random_input(std::mt19937_64& rng, std::size_t m) {
  std::uniform_real_distribution<double> d(-0.5, 1.5);
  std::vector<double> x(m);
  for (auto& v : x) v = d(rng);
  return x;
}

}  // namespace

TEST(RbfNetwork, HasThePapersParameterCount) {
  NetworkState learned;
  RbfNetwork net(10, 5, RbfnParams{}, learned);
  EXPECT_EQ(net.num_parameters(), 640u);  // 40*5 weights + 40*10 centres + 40 widths
}

TEST(RbfNetwork, AnalyticJacobianMatchesCentralDifferences) {
  NetworkState learned;
  RbfNetwork net(10, 5, spread_params(), learned);
  std::mt19937_64 rng(7);
  // Make the weights diverse so every block of the Jacobian is exercised.
  std::vector<double> theta(net.parameters().begin(), net.parameters().end());
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  for (std::size_t k = 0; k < 200; ++k) theta[k] = w(rng);
  net.set_parameters(theta);
  const auto x = random_input(rng, 10);
  const Eigen::MatrixXd G = net.output_jacobian(x);
  const double worst = test_support::worst_central_difference_error(net, theta, x, G);
  EXPECT_LT(worst, 1e-6);
}

TEST(RbfNetwork, StructuredGramAndStepEqualTheTextbookStepOnTheDenseJacobian) {
  NetworkState learned;
  RbfNetwork net(10, 5, spread_params(), learned);
  std::mt19937_64 rng(11);
  const auto x = random_input(rng, 10);
  const Eigen::MatrixXd G = net.output_jacobian(x);  // also evaluates at x
  SmallMatrix A(5, 5);
  net.gram(1.0, A);
  const Eigen::MatrixXd GGt = G * G.transpose();
  EXPECT_LT((Eigen::MatrixXd(A) - GGt).norm(), 1e-12 * GGt.norm());

  // One step: candidate - theta must equal textbook (G^T G + mu I)^-1 G^T e (with J = -G, v = e).
  const Eigen::VectorXd e = Eigen::VectorXd::Random(5);
  const double mu = 0.03;
  SmallMatrix S = A;
  S.diagonal().array() += mu;
  const SmallVector y = S.llt().solve(SmallVector(e));
  const Eigen::VectorXd before = Eigen::Map<const Eigen::VectorXd>(net.parameters().data(), 640);
  ASSERT_TRUE(net.propose(1.0, y));
  net.accept_candidate();
  const Eigen::VectorXd step = Eigen::Map<const Eigen::VectorXd>(net.parameters().data(), 640) - before;
  const Eigen::VectorXd textbook = lm_step_textbook(-G, e, mu);
  EXPECT_LT((step - textbook).norm(), 1e-9 * textbook.norm());
}

TEST(RbfNetwork, WeightsOnlyGramIsThatOfTheWeightColumns) {
  // rbfn.train weights: G keeps only the weight columns, so G G^T is diagonal (exact zeros off it).
  NetworkState learned;
  RbfNetwork net(10, 5, weights_only_params(), learned);
  std::mt19937_64 rng(13);
  const auto x = random_input(rng, 10);
  const Eigen::MatrixXd Gw = net.output_jacobian(x).leftCols(40 * 5);  // also evaluates at x
  SmallMatrix A(5, 5);
  net.gram(1.0, A);
  ASSERT_TRUE(net.gram_is_diagonal());
  const Eigen::MatrixXd GGt = Gw * Gw.transpose();
  for (Eigen::Index j = 0; j < 5; ++j)
    for (Eigen::Index k = 0; k < 5; ++k) EXPECT_TRUE(j == k || A(j, k) == 0.0) << j << ", " << k;
  EXPECT_LT((Eigen::MatrixXd(A) - GGt).norm(), 1e-12 * GGt.norm());
}

TEST(RbfNetwork, WeightsOnlyCandidateOutputIsTheForwardPassAtTheCandidate) {
  // propose() sums the candidate's O as it forms the weights; that must be, bit for bit, the
  // forward pass at the accepted parameters (the same sums in the same order).
  NetworkState learned;
  RbfNetwork net(10, 5, weights_only_params(), learned);
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g(0.0, 0.3);
  for (int trial = 0; trial < 50; ++trial) {
    const auto x = random_input(rng, 10);
    net.evaluate(x);
    SmallVector y(5);
    for (Eigen::Index j = 0; j < 5; ++j) y[j] = g(rng);
    ASSERT_TRUE(net.propose(1.0, y));
    std::array<double, 5> u_candidate{};
    ASSERT_TRUE(net.evaluate_candidate(u_candidate));
    const Eigen::VectorXd before = learned.theta;
    net.accept_candidate();
    EXPECT_TRUE(learned.theta.tail(640 - 200) == before.tail(640 - 200));  // centres, widths kept
    const auto u = net.evaluate(x);
    for (std::size_t j = 0; j < 5; ++j) ASSERT_EQ(u[j], u_candidate[j]) << "trial " << trial << " j " << j;
  }
}

TEST(RbfNetwork, PaperInitialisationWithRawInputsHasVanishingGaussians) {
  // What the README reports: centres 25 / widths 20 against references of hundreds of mm/deg.
  NetworkState learned;
  RbfNetwork net(10, 5, RbfnParams{}, learned);
  const std::vector<double> x = {-430, 0, 60.8, 0, 57.8, 0, -1.55, 0, -56.3, 0};  // Case 2 start
  const auto u = net.evaluate(x);
  for (double v : u) EXPECT_LT(std::abs(v), 1e-12);
  const Eigen::MatrixXd G = net.output_jacobian(x);
  EXPECT_LT(G.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RbfNetwork, WidthsStayAtLeastMinWidth) {
  RbfnParams p = spread_params();
  p.min_width = 0.05;
  NetworkState learned;
  RbfNetwork net(2, 1, p, learned);
  std::vector<double> theta(net.parameters().begin(), net.parameters().end());
  for (std::size_t i = 0; i < p.hidden; ++i) theta[theta.size() - 1 - i] = -3.0;
  net.set_parameters(theta);
  for (std::size_t i = 0; i < p.hidden; ++i) EXPECT_EQ(net.parameters()[theta.size() - 1 - i], 0.05);
  // Large steepest-descent steps that would push widths negative are projected.
  const std::vector<double> x = {0.3, 0.7};
  const std::vector<double> e = {-50.0};
  for (int n = 0; n < 50; ++n) {
    net.evaluate(x);
    net.train_steepest_descent(e, 10.0);
  }
  for (std::size_t i = 0; i < p.hidden; ++i) EXPECT_GE(net.parameters()[theta.size() - 1 - i], 0.05);
}

TEST(RbfNetwork, OutputStaysWithinTheBound) {
  RbfnParams p = spread_params();
  p.output_bound = 1.5;
  NetworkState learned;
  RbfNetwork net(2, 2, p, learned);
  const std::vector<double> x = {0.5, 0.5};
  const std::vector<double> e = {100.0, -100.0};
  for (int n = 0; n < 200; ++n) {
    net.evaluate(x);
    net.train_lm(e);
  }
  const auto u = net.evaluate(x);
  EXPECT_LE(std::abs(u[0]), 1.5);
  EXPECT_LE(std::abs(u[1]), 1.5);
  EXPECT_GT(u[0], 1.4);  // pushed toward the bound, never beyond it
  EXPECT_LT(u[1], -1.4);
}
