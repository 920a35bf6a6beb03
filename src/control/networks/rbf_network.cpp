#include "control/networks/rbf_network.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "control/networks/rbf_kernels.hpp"

namespace armbench::control {

RbfNetwork::RbfNetwork(std::size_t inputs, std::size_t outputs, const RbfnParams& params, NetworkState& learned)
    : m_(inputs), s_(params.hidden), n_(outputs), params_(params), learned_(learned) {
  check_network_sizes("rbfn", m_, s_, n_);
  const auto P = static_cast<Eigen::Index>(s_ * n_ + s_ * m_ + s_);
  learned_.theta.setZero(P);
  candidate_.setZero(P);
  x_.setZero(static_cast<Eigen::Index>(m_));
  h_.setZero(static_cast<Eigen::Index>(s_));
  d2_.setZero(static_cast<Eigen::Index>(s_));
  g_.setZero(static_cast<Eigen::Index>(s_));
  h_c_.setZero(static_cast<Eigen::Index>(s_));
  d2_c_.setZero(static_cast<Eigen::Index>(s_));
  O_.setZero(static_cast<Eigen::Index>(n_));
  u_.setZero(static_cast<Eigen::Index>(n_));
  slope_.setZero(static_cast<Eigen::Index>(n_));
  O_c_.setZero(static_cast<Eigen::Index>(n_));
  reset_parameters();
}

void RbfNetwork::reset_parameters() noexcept {
  double* w = learned_.theta.data();
  double* z = w + s_ * n_;
  double* sigma = z + s_ * m_;
  for (std::size_t k = 0; k < s_ * n_; ++k) w[k] = params_.initial_weight;
  // Optional deterministic spread of the centres (a fixed LCG, so runs are reproducible). With
  // spread 0 (paper) every neuron starts identical and, receiving identical gradients, stays so.
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (std::size_t k = 0; k < s_ * m_; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double unit = static_cast<double>(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;  // [-1, 1)
    z[k] = params_.initial_centre + params_.initial_centre_spread * unit;
  }
  for (std::size_t i = 0; i < s_; ++i) sigma[i] = params_.initial_width;
  learned_.mu = params_.mu_initial;
}

void RbfNetwork::forward(const double* p, double* h, double* d2, double* O, double* u_out) const noexcept {
  const double* w = p;
  const double* z = p + s_ * n_;
  const double* sigma = z + s_ * m_;
  rbf_kernels::with_outputs(n_, [&](auto N) {  // h, |X - Z|^2, O = sum w h (eq. 3)
    rbf_kernels::gaussian_layer<N>(s_, m_, x_.data(), w, z, sigma, h, d2, O);
  });
  output_layer(O, u_out);
}

void RbfNetwork::output_layer(const double* O, double* u_out) const noexcept {
  if (params_.output_layer == RbfnOutputLayer::Linear) {
    for (std::size_t j = 0; j < n_; ++j) u_out[j] = O[j];  // eq. 3's linear output neurons
    return;
  }
  const double U = params_.output_bound;
  for (std::size_t j = 0; j < n_; ++j) u_out[j] = U * std::tanh(O[j] / U);  // the nonlinear transformation layer
}

std::span<const double> RbfNetwork::evaluate(std::span<const double> x) noexcept {
  for (std::size_t k = 0; k < m_; ++k) x_[static_cast<Eigen::Index>(k)] = x[k];
  forward(learned_.theta.data(), h_.data(), d2_.data(), O_.data(), u_.data());
  const double U = params_.output_bound;
  const bool linear = params_.output_layer == RbfnOutputLayer::Linear;
  for (std::size_t j = 0; j < n_; ++j) {
    const double t = u_[static_cast<Eigen::Index>(j)] / U;
    slope_[static_cast<Eigen::Index>(j)] = linear ? 1.0 : 1.0 - t * t;  // du/dO of U tanh(O / U), or 1
  }
  return output();
}

void RbfNetwork::gram(double gain, SmallMatrix& A) const noexcept {
  const auto n = static_cast<Eigen::Index>(n_);
  A.resize(n, n);
  if (params_.train == RbfnTrain::Weights) {
    gram_weights(gain, A);
    return;
  }
  const double* w = learned_.theta.data();
  const double* sigma = w + s_ * n_ + s_ * m_;
  // The sums over every neuron for the n (n + 1) / 2 entries, in registers (rbf_kernels.hpp).
  double lower[kMaxNetworkOutputs * kMaxNetworkOutputs];
  double hh = 0.0;
  rbf_kernels::with_outputs(n_,
                            [&](auto N) { rbf_kernels::gram_sums<N>(s_, w, sigma, h_.data(), d2_.data(), hh, lower); });
  for (Eigen::Index j = 0; j < n; ++j) {
    double* row = lower + j * n;
    row[j] += hh;
    for (Eigen::Index k = 0; k <= j; ++k) {
      A(j, k) = row[k] * (gain * gain * slope_[j] * slope_[k]);
      A(k, j) = A(j, k);
    }
  }
}

void RbfNetwork::gram_weights(double gain, SmallMatrix& A) const noexcept {
  // G has no centre/width columns: G G^T = diag(s_j^2 sum_i h_i^2), the terms gram() forms for
  // every output with c_i = 0 (the same operations on the diagonal; the rest exact zeros).
  double hh = 0.0;
  for (std::size_t i = 0; i < s_; ++i) {
    const double hi = h_[static_cast<Eigen::Index>(i)];
    hh += hi * hi;
  }
  A.setZero();
  for (Eigen::Index j = 0; j < A.rows(); ++j) A(j, j) = hh * (gain * gain * slope_[j] * slope_[j]);
}

void RbfNetwork::apply_transpose(double gain, const double* y, double* dtheta) const noexcept {
  // dtheta = G^T y with G = gain * du/dtheta (structure in the header).
  const double* w = learned_.theta.data();
  const double* z = w + s_ * n_;
  const double* sigma = z + s_ * m_;
  double* dw = dtheta;
  double* dz = dtheta + s_ * n_;
  double* dsigma = dz + s_ * m_;
  double sy[kMaxNetworkOutputs];
  for (std::size_t j = 0; j < n_; ++j) sy[j] = gain * slope_[static_cast<Eigen::Index>(j)] * y[j];
  const double* x = x_.data();
  for (std::size_t i = 0; i < s_; ++i) {
    const double hi = h_[static_cast<Eigen::Index>(i)];
    const double* wi = w + i * n_;
    double gi = 0.0;
    for (std::size_t j = 0; j < n_; ++j) {
      dw[i * n_ + j] = sy[j] * hi;  // eq. 7 (push-through form)
      gi += wi[j] * sy[j];
    }
    const double s2 = sigma[i] * sigma[i];
    const double a = gi * hi / s2;
    const double* zi = z + i * m_;
    for (std::size_t k = 0; k < m_; ++k) dz[i * m_ + k] = a * (x[k] - zi[k]);  // eq. 8
    dsigma[i] = a * d2_[static_cast<Eigen::Index>(i)] / sigma[i];              // eq. 9
  }
}

bool RbfNetwork::propose(double gain, const SmallVector& y) noexcept {
  // candidate = theta + G^T y (eqs. 11-13) in one pass: the structured product of apply_transpose
  // (eqs. 7-9) added as it is formed, with the same operations in the same order.
  double sy[kMaxNetworkOutputs];
  for (std::size_t j = 0; j < n_; ++j) sy[j] = gain * slope_[static_cast<Eigen::Index>(j)] * y[j];
  if (params_.train == RbfnTrain::Weights) return propose_weights(sy);  // reading R8 "weights"
  rbf_kernels::with_outputs(n_, [&](auto N) {
    rbf_kernels::candidate_all<N>(s_, m_, x_.data(), learned_.theta.data(), h_.data(), d2_.data(), sy,
                                  params_.min_width, candidate_.data());
  });
  return candidate_.allFinite();
}

bool RbfNetwork::propose_weights(const double* sy) noexcept {
  // Only the weights move (eq. 7 + eq. 11); centres and widths stay theta's, so the candidate's
  // Gaussians are h of the last evaluate() and its O_j = sum_i w'_ij h_i is summed here, as each
  // w'_ij is formed, in forward()'s order (evaluate_candidate() then only applies the output layer).
  bool finite = false;
  rbf_kernels::with_outputs(n_, [&](auto N) {
    finite =
        rbf_kernels::candidate_weights<N>(s_, learned_.theta.data(), h_.data(), sy, candidate_.data(), O_c_.data());
  });
  // A non-finite weight makes its O_j non-finite (0 <= h_i <= 1: inf h = inf, inf 0 = NaN, and
  // inf or NaN stays so in the sum), so the weights are scanned only when some O_j is not finite.
  return finite || candidate_.head(static_cast<Eigen::Index>(s_ * n_)).allFinite();
}

bool RbfNetwork::evaluate_candidate(std::span<double> u_candidate) const noexcept {
  if (params_.train == RbfnTrain::Weights)
    output_layer(O_c_.data(), u_candidate.data());  // O of the candidate: propose_weights()
  else
    forward(candidate_.data(), h_c_.data(), d2_c_.data(), O_c_.data(), u_candidate.data());
  for (std::size_t j = 0; j < n_; ++j)
    if (!std::isfinite(u_candidate[j])) return false;
  return true;
}

void RbfNetwork::accept_candidate() noexcept {
  if (params_.train == RbfnTrain::Weights) {
    // The candidate holds new weights only (propose_weights()); theta keeps its centres and widths.
    std::copy_n(candidate_.data(), s_ * n_, learned_.theta.data());
    return;
  }
  learned_.theta.swap(candidate_);
}

LmOutcome RbfNetwork::train_lm(std::span<const double> e) noexcept {
  double u_c[kMaxNetworkOutputs];
  return lm_online_step(*this, e, learned_.mu, lm_settings(params_), std::span<double>(u_c, n_));
}

bool RbfNetwork::train_steepest_descent(std::span<const double> e, double rate) noexcept {
  SmallVector y(static_cast<Eigen::Index>(n_));
  for (std::size_t j = 0; j < n_; ++j) y[static_cast<Eigen::Index>(j)] = rate * e[j];
  if (!propose(params_.forward_gain, y)) return false;
  accept_candidate();
  return true;
}

void RbfNetwork::set_parameters(std::span<const double> theta) {
  if (theta.size() != num_parameters())
    throw std::invalid_argument("rbfn: set_parameters needs " + std::to_string(num_parameters()) + " values");
  const auto width_begin = s_ * n_ + s_ * m_;
  for (std::size_t k = 0; k < theta.size(); ++k)
    learned_.theta[static_cast<Eigen::Index>(k)] = k >= width_begin ? std::max(theta[k], params_.min_width) : theta[k];
}

Eigen::MatrixXd RbfNetwork::output_jacobian(std::span<const double> x) { return dense_output_jacobian(*this, x); }

}  // namespace armbench::control
