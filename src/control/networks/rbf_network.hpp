#pragma once
// The RBFN of the SFRBFNC (paper eq. 3, Fig. 4) with a bounded output layer and its online
// Levenberg-Marquardt training (eqs. 5-13).
//
// Inputs : x (m values, already mapped by the caller's input scale/offset); for training, the
//          residual e (n values, the tracking errors e_j(k), eq. 10).
// Outputs: u_R,j = U tanh(O_j / U) (or O_j with rbfn.output_layer linear), O_j = sum_i w_ij h_i,
//          h_i = exp(-|x - Z_i|^2 / (2 sigma_i^2)). With rbfn.train weights, LM corrects only w
//          (G loses its centre and width columns: c_i = 0 below, and their step is zero).
//
// Parameters theta (P = s n + s m + s; 640 for 10-40-5), laid out as
//   [w_ij at i*n + j | z_ik at s*n + i*m + k | sigma_i at s*n + s*m + i].
// The Jacobian G = du/dtheta has a structure that makes G G^T (n x n) and G^T y cost O(P):
//   du_j/dw_ij = s_j h_i,  du_j/dz_ik = s_j w_ij h_i (x_k - z_ik)/sigma_i^2,
//   du_j/dsigma_i = s_j w_ij h_i |x - Z_i|^2 / sigma_i^3,  s_j = 1 - tanh^2(O_j / U),
//   (G G^T)_jk = s_j s_k (delta_jk sum_i h_i^2 + sum_i w_ij w_ik c_i),
//   c_i = h_i^2 |x - Z_i|^2 / sigma_i^4 (1 + |x - Z_i|^2 / sigma_i^2).
// The learned part (theta, mu) is a NetworkState owned by the caller (the controller's
// LearnedState) and bound at construction; the network object holds the structure and the
// per-sample caches. All buffers are allocated in the constructor; evaluate/train allocate nothing.
#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "control/controller_params.hpp"
#include "control/networks/lm_step.hpp"
#include "control/networks/network_state.hpp"

namespace armbench::control {

class RbfNetwork {
 public:
  /// Sizes `learned` (theta of P values) and writes the initial parameters and mu_0 into it.
  RbfNetwork(std::size_t inputs, std::size_t outputs, const RbfnParams& params, NetworkState& learned);
  RbfNetwork(const RbfNetwork&) = delete;
  RbfNetwork& operator=(const RbfNetwork&) = delete;

  std::size_t num_inputs() const noexcept { return m_; }
  std::size_t num_hidden() const noexcept { return s_; }
  std::size_t num_outputs() const noexcept { return n_; }
  /// max_i h_i at the last evaluate().
  double max_activation() const noexcept { return h_.size() > 0 ? h_.maxCoeff() : 0.0; }
  std::size_t num_parameters() const noexcept { return static_cast<std::size_t>(learned_.theta.size()); }
  NetworkLayout layout() const noexcept {
    return {"rbfn", {m_, s_, n_}, params_.mu_min, params_.mu_max, s_ * n_ + s_ * m_, params_.min_width};
  }

  /// Back to the initial parameters (paper: centres 25, widths 20, weights 0.2) and mu_0.
  void reset_parameters() noexcept;

  /// Forward pass at the current parameters; caches what training needs. Returns u_R.
  std::span<const double> evaluate(std::span<const double> x) noexcept;
  /// u_R of the last evaluate().
  std::span<const double> output() const noexcept { return {u_.data(), n_}; }

  /// One online LM step at the input of the last evaluate() with residual e (forward gain M,
  /// mu adapted by eta within bounds). Parameters change only if the step lowers the cost.
  LmOutcome train_lm(std::span<const double> e) noexcept;
  /// One steepest-descent step theta += rate * M * G^T e at the last evaluate() input (for the
  /// LM-vs-steepest-descent comparison). Non-finite candidates are rejected.
  bool train_steepest_descent(std::span<const double> e, double rate) noexcept;

  double mu() const noexcept { return learned_.mu; }
  std::span<const double> parameters() const noexcept { return {learned_.theta.data(), num_parameters()}; }
  /// Replaces theta (size P); widths are clamped to >= min_width.
  void set_parameters(std::span<const double> theta);
  /// set_parameters(loaded.theta) and mu = loaded.mu (a learned state read from a file).
  void restore(const NetworkState& loaded) {
    set_parameters({loaded.theta.data(), static_cast<std::size_t>(loaded.theta.size())});
    learned_.mu = loaded.mu;
  }

  /// Dense G = du/dtheta (n x P) at x for the current parameters. Allocates (tests, benchmark).
  Eigen::MatrixXd output_jacobian(std::span<const double> x);

  // The interface lm_online_step() drives (see lm_step.hpp).
  void gram(double gain, SmallMatrix& A) const noexcept;
  bool propose(double gain, const SmallVector& y) noexcept;
  bool evaluate_candidate(std::span<double> u_candidate) const noexcept;
  void accept_candidate() noexcept;
  /// G G^T is diagonal (rbfn.train weights), so lm_online_step() solves it without a Cholesky.
  bool gram_is_diagonal() const noexcept { return params_.train == RbfnTrain::Weights; }
  /// dtheta = gain * G^T y at the last evaluate() input (the structured product; no G is formed).
  void apply_transpose(double gain, const double* y, double* dtheta) const noexcept;

 private:
  // Forward pass with parameters p at input x_; writes h, d2, O, u (u_out) and optionally s.
  void forward(const double* p, double* h, double* d2, double* O, double* u_out) const noexcept;
  // The rbfn.train weights forms of gram() and propose() (sy_j = gain s_j y_j).
  void gram_weights(double gain, SmallMatrix& A) const noexcept;
  bool propose_weights(const double* sy) noexcept;
  // u = U tanh(O / U), or O (rbfn.output_layer linear).
  void output_layer(const double* O, double* u_out) const noexcept;

  std::size_t m_, s_, n_;
  RbfnParams params_;
  NetworkState& learned_;  // theta, mu: the caller's learned state
  Eigen::VectorXd candidate_;
  Eigen::VectorXd x_, h_, d2_, O_, u_, slope_, g_;  // caches of the last evaluate()
  mutable Eigen::VectorXd h_c_, d2_c_, O_c_;        // the candidate's forward pass (O_c_: propose_weights())
};

}  // namespace armbench::control
