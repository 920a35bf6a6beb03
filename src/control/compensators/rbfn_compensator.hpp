#pragma once
// The SFRBFNC's compensator: the RBFN of networks/rbf_network.hpp on the input vector of
// section 3.2, trained online by Levenberg-Marquardt on the tracking errors.
//
// Inputs (per sample, P fuzzy joints): theta_r,i(k) and e_i(k) (compensator.hpp).
//   X(k) = [theta_r1, e1, ..., theta_rP, eP] in the units of rbfn.input_units (mm/deg, or m/rad),
//   each mapped as x_m = input_scale[m] (X_m - input_offset[m])   (RbfnParams; identity by default)
// Outputs: u_R(k) = RBFN(x; theta(k)) (eq. 3, output layer per rbfn.output_layer); learn() takes
//   one LM step on the residual r_j = c_j e_j(k) (eqs. 10-13; c_j = 1, the SI factor, or beta^1_j
//   per rbfn.residual, saturated to the universe +-L for `fuzzy`) and leaves theta(k+1) in the
//   bound NetworkState.
#include <vector>

#include "control/compensators/compensator.hpp"
#include "control/controller_params.hpp"
#include "control/networks/rbf_network.hpp"

namespace armbench::control {

class RbfnCompensator final : public Compensator {
 public:
  /// `joints` = P; input_scale / input_offset already broadcast to 2 P values, beta_error to P.
  RbfnCompensator(std::size_t joints, const RbfnParams& params, std::vector<double> input_scale,
                  std::vector<double> input_offset, const std::vector<double>& beta_error, double universe_limit,
                  NetworkState& learned);

  void evaluate(const CompensatorSample& sample, std::span<double> u_R) noexcept override;
  bool learn(const CompensatorSample& sample) noexcept override;
  std::optional<NetworkLayout> network_layout() const noexcept override { return net_.layout(); }
  void restore(const NetworkState& loaded) override { net_.restore(loaded); }
  double activity() const noexcept override { return net_.max_activation(); }

 private:
  std::size_t p_;
  std::vector<double> scale_, offset_;
  std::vector<double> unit_;      // per joint: 1 or the SI factor of rbfn.input_units
  std::vector<double> residual_;  // per joint: c_j of rbfn.residual
  double residual_limit_;         // |r_j| bound: the universe L for `fuzzy`, else infinite
  std::vector<double> x_;         // scratch: the mapped input X(k)
  std::vector<double> r_;         // scratch: the residual
  RbfNetwork net_;
};

}  // namespace armbench::control
