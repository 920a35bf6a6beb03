#pragma once
// The coupling BP network of the HFNC baseline (our reading of Huang & Lian [16] and the
// modified HFNC of Lin & Lian [17], as the paper's discussion describes them): one tanh hidden
// layer and a bounded output layer, trained online per sample by LM (push-through form, the
// same accept/reject loop as the RBFN) or by steepest descent.
//
// Inputs : x (m values); for training the residual e (n tracking errors).
// Outputs: u_j = U tanh(O_j / U), O_j = sum_h V_jh a_h + c_j, a_h = tanh(sum_k W_hk x_k + b_h).
// Parameters theta (P = H m + H + n H + n), laid out [W (h*m + k) | b | V (j*H + h) | c].
// G = du/dtheta is structured like the RBFN's, so G G^T and G^T y cost O(P):
//   du_j/dV_jh = s_j a_h, du_j/dc_j = s_j, du_j/dW_hk = s_j V_jh a'_h x_k, du_j/db_h = s_j V_jh a'_h,
//   a'_h = 1 - a_h^2, (G G^T)_jk = s_j s_k (delta_jk (|a|^2 + 1) + sum_h V_jh V_kh a'_h^2 (|x|^2 + 1)).
// The learned part (theta, mu) is a NetworkState owned by the caller and bound at construction.
#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "control/controller_params.hpp"
#include "control/networks/lm_step.hpp"
#include "control/networks/network_state.hpp"

namespace armbench::control {

class CouplingNetwork {
 public:
  /// Sizes `learned` (theta of P values) and writes the initial weights and mu_0 into it.
  CouplingNetwork(std::size_t inputs, std::size_t outputs, const HfncParams& params, NetworkState& learned);
  CouplingNetwork(const CouplingNetwork&) = delete;
  CouplingNetwork& operator=(const CouplingNetwork&) = delete;

  std::size_t num_outputs() const noexcept { return n_; }
  std::size_t num_parameters() const noexcept { return static_cast<std::size_t>(learned_.theta.size()); }
  NetworkLayout layout() const noexcept {
    return {"coupling", {m_, H_, n_}, params_.mu_min, params_.mu_max, num_parameters(), 0.0};
  }
  void reset_parameters() noexcept;  ///< deterministic initial weights from params.seed

  std::span<const double> evaluate(std::span<const double> x) noexcept;
  std::span<const double> output() const noexcept { return {u_.data(), n_}; }
  /// LM (params.use_lm) or steepest descent, at the input of the last evaluate().
  LmOutcome train(std::span<const double> e) noexcept;

  double mu() const noexcept { return learned_.mu; }
  std::span<const double> parameters() const noexcept { return {learned_.theta.data(), num_parameters()}; }
  void set_parameters(std::span<const double> theta);  ///< size P, else std::invalid_argument
  /// set_parameters(loaded.theta) and mu = loaded.mu (a learned state read from a file).
  void restore(const NetworkState& loaded) {
    set_parameters({loaded.theta.data(), static_cast<std::size_t>(loaded.theta.size())});
    learned_.mu = loaded.mu;
  }
  Eigen::MatrixXd output_jacobian(std::span<const double> x);  ///< dense du/dtheta; allocates

  // lm_online_step() interface
  void gram(double gain, SmallMatrix& A) const noexcept;
  bool gram_is_diagonal() const noexcept { return false; }
  bool propose(double gain, const SmallVector& y) noexcept;
  bool evaluate_candidate(std::span<double> u_candidate) const noexcept;
  void accept_candidate() noexcept { learned_.theta.swap(candidate_); }
  /// dtheta = gain * G^T y at the last evaluate() input (the structured product; no G is formed).
  void apply_transpose(double gain, const double* y, double* dtheta) const noexcept;

 private:
  void forward(const double* p, double* a, double* u_out) const noexcept;

  std::size_t m_, H_, n_;
  HfncParams params_;
  NetworkState& learned_;  // theta, mu: the caller's learned state
  Eigen::VectorXd candidate_;
  Eigen::VectorXd x_, a_, u_, slope_;
  mutable Eigen::VectorXd a_c_;
};

}  // namespace armbench::control
