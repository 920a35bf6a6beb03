#pragma once
// Levenberg-Marquardt steps (paper eqs. 5-9) in two algebraically equal forms, and the online
// accept/reject loop of section 3.2 shared by the RBFN and the HFNC coupling network.
//
// Notation (paper): residual v (n), Jacobian J = dv/dx (n x P), damping mu.
//   textbook (eq. 5):  dx = -(J^T J + mu I_P)^-1 J^T v          a P x P solve
//   push-through:      dx = -J^T (J J^T + mu I_n)^-1 v          an n x n solve
// They are equal because (J^T J + mu I) J^T = J^T (J J^T + mu I). With P = 640 and n = 5 the
// second needs about four orders of magnitude fewer operations.
//
// The online loop (lm_online_step): the networks learn model-free with forward gain M, i.e.
// the residual after a parameter change is predicted as e' = e - M (u(theta') - u(theta))
// (de/du = -M). A step is tried with the current mu; if it does not lower E = 1/2 |e'|^2 it is
// discarded and retried with mu * eta (up to max_tries, paper: "the step will be repeated with
// mu multiplied by eta"); an accepted step divides mu by eta for the next sample. mu stays in
// [mu_min, mu_max]. Rejected or non-finite candidates leave the parameters untouched.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace armbench::control {

/// Largest number of network outputs (controlled paper joints) the fixed-size solve supports.
inline constexpr int kMaxNetworkOutputs = 8;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxNetworkOutputs, kMaxNetworkOutputs>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxNetworkOutputs, 1>;

/// Textbook eq. (5): dx = -(J^T J + mu I)^-1 J^T v. Allocates; for tests and the benchmark.
inline Eigen::VectorXd lm_step_textbook(const Eigen::MatrixXd& J, const Eigen::VectorXd& v, double mu) {
  Eigen::MatrixXd H = J.transpose() * J;
  H.diagonal().array() += mu;
  return -H.ldlt().solve(J.transpose() * v);
}

/// Push-through form: dx = -J^T (J J^T + mu I)^-1 v. Allocates; for tests and the benchmark.
inline Eigen::VectorXd lm_step_push_through(const Eigen::MatrixXd& J, const Eigen::VectorXd& v, double mu) {
  Eigen::MatrixXd S = J * J.transpose();
  S.diagonal().array() += mu;
  return -J.transpose() * S.llt().solve(v);
}

struct LmSettings {
  double eta = 10.0;
  double mu_min = 1e-6;
  double mu_max = 1e6;
  std::size_t max_tries = 4;
  double forward_gain = 1.0;  ///< M: de/du = -M
};

/// The LM settings of a network's parameter struct (RbfnParams, HfncParams: the same names).
template <class Params>
LmSettings lm_settings(const Params& p) noexcept {
  LmSettings s;
  s.eta = p.eta;
  s.mu_min = p.mu_min;
  s.mu_max = p.mu_max;
  s.max_tries = p.max_tries;
  s.forward_gain = p.forward_gain;
  return s;
}

/// Throws std::invalid_argument unless 1 <= outputs <= kMaxNetworkOutputs and inputs, hidden > 0.
inline void check_network_sizes(const char* tag, std::size_t inputs, std::size_t hidden, std::size_t outputs) {
  if (outputs == 0 || outputs > static_cast<std::size_t>(kMaxNetworkOutputs))
    throw std::invalid_argument(std::string(tag) + ": outputs must be 1.." + std::to_string(kMaxNetworkOutputs));
  if (inputs == 0 || hidden == 0)
    throw std::invalid_argument(std::string(tag) + ": inputs and hidden must be positive");
}

struct LmOutcome {
  bool accepted = false;
  std::size_t tries = 0;
  double cost_before = 0.0;  ///< 1/2 |e|^2
  double cost_after = 0.0;   ///< 1/2 |e'|^2 of the accepted candidate (= cost_before if none)
  bool non_finite = false;   ///< a candidate was non-finite (rejected)
};

/// y = (A + mu I)^-1 rhs by Cholesky (the n x n solve of the push-through form). False if
/// A + mu I is not positive definite or y is not finite. With `diagonal` (A diagonal) the factor
/// is l_j = sqrt(A_jj + mu) and the two triangular solves give y_j = (rhs_j / l_j) / l_j: the
/// operations Eigen's LLT performs on a diagonal matrix (its other terms are exact zeros), so y
/// is the same bit for bit, without the factorisation's and the solves' loops.
inline bool solve_damped(const SmallMatrix& A, double mu, const SmallVector& rhs, bool diagonal,
                         SmallVector& y) noexcept {
  const Eigen::Index n = A.rows();
  y.resize(n);
  if (diagonal) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = A(j, j) + mu;
      if (d <= 0.0) return false;  // LLT's test: not positive definite
      const double l = std::sqrt(d);
      y[j] = rhs[j] / l / l;
    }
    return y.allFinite();
  }
  SmallMatrix S = A;
  S.diagonal().array() += mu;
  const Eigen::LLT<SmallMatrix> llt(S);
  y = llt.solve(rhs);
  return llt.info() == Eigen::Success && y.allFinite();
}

/// The online LM step on a network `net` that has just been evaluated at the current input.
/// Net provides (all noexcept, allocation-free):
///   std::size_t num_outputs() const;
///   void gram(double gain, SmallMatrix& A) const;   // A = G G^T, G = gain * du/dtheta
///   bool gram_is_diagonal() const;                   // A is diagonal by construction
///   bool propose(double gain, const SmallVector& y); // candidate = theta + G^T y (projected); false if non-finite
///   bool evaluate_candidate(std::span<double> u_candidate) const; // false if non-finite (after propose)
///   void accept_candidate();
///   std::span<const double> output() const;         // u(theta) at the current input
/// scratch must have net.num_outputs() entries.
template <class Net>
LmOutcome lm_online_step(Net& net, std::span<const double> e, double& mu, const LmSettings& s,
                         std::span<double> u_candidate) noexcept {
  LmOutcome out;
  const auto n = static_cast<Eigen::Index>(net.num_outputs());
  double e2 = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) e2 += e[j] * e[j];
  out.cost_before = 0.5 * e2;
  out.cost_after = out.cost_before;
  if (!(e2 > 0.0)) return out;  // nothing to learn (or NaN, which the caller never passes)

  SmallMatrix A(n, n);
  net.gram(s.forward_gain, A);
  const bool diagonal = net.gram_is_diagonal();
  SmallVector rhs(n);
  for (Eigen::Index j = 0; j < n; ++j) rhs[j] = e[j];
  SmallVector y(n);
  const std::span<const double> u = net.output();
  for (std::size_t attempt = 0; attempt < s.max_tries; ++attempt) {
    ++out.tries;
    // (G G^T + mu I) y = e; the candidate is theta + G^T y (push-through form of eq. 5).
    bool ok =
        solve_damped(A, mu, rhs, diagonal, y) && net.propose(s.forward_gain, y) && net.evaluate_candidate(u_candidate);
    double cost = 0.0;
    if (ok) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const double r = e[j] - s.forward_gain * (u_candidate[j] - u[j]);
        cost += 0.5 * r * r;
      }
      ok = std::isfinite(cost);
    }
    if (!ok) out.non_finite = true;
    if (ok && cost < out.cost_before) {
      net.accept_candidate();
      out.accepted = true;
      out.cost_after = cost;
      mu = std::max(mu / s.eta, s.mu_min);
      return out;
    }
    mu = std::min(mu * s.eta, s.mu_max);
  }
  return out;
}

/// Dense G = du/dtheta (outputs x parameters) of a network at input x, built row by row from its
/// structured product G^T y (y = unit vectors). Allocates: for tests and benchmarks only.
template <class Net>
Eigen::MatrixXd dense_output_jacobian(Net& net, std::span<const double> x) {
  net.evaluate(x);
  const auto n = static_cast<Eigen::Index>(net.num_outputs());
  const auto P = static_cast<Eigen::Index>(net.num_parameters());
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, P);
  Eigen::VectorXd row(P);
  for (Eigen::Index j = 0; j < n; ++j) {
    double y[kMaxNetworkOutputs] = {};
    y[j] = 1.0;
    net.apply_transpose(1.0, y, row.data());
    G.row(j) = row.transpose();
  }
  return G;
}

}  // namespace armbench::control
