#include "control/compensators/rbfn_compensator.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "common/robot_layout.hpp"
#include "common/units.hpp"

namespace armbench::control {
namespace {

double si_factor(std::size_t joint) {
  return joint < kNumJoints ? units::si_per_controller_unit(kJointKinds[joint]) : 1.0;
}

}  // namespace

RbfnCompensator::RbfnCompensator(std::size_t joints, const RbfnParams& params, std::vector<double> input_scale,
                                 std::vector<double> input_offset, const std::vector<double>& beta_error,
                                 double universe_limit, NetworkState& learned)
    : p_(joints),
      scale_(std::move(input_scale)),
      offset_(std::move(input_offset)),
      unit_(joints, 1.0),
      residual_(joints, 1.0),
      residual_limit_(params.residual == RbfnResidual::Fuzzy ? universe_limit
                                                             : std::numeric_limits<double>::infinity()),
      x_(2 * joints, 0.0),
      r_(joints, 0.0),
      net_(2 * joints, joints, params, learned) {
  for (std::size_t i = 0; i < p_; ++i) {
    if (params.input_units == RbfnInputUnits::Si) unit_[i] = si_factor(i);
    if (params.residual == RbfnResidual::Si) residual_[i] = si_factor(i);
    const bool fuzzy = params.residual == RbfnResidual::Fuzzy || params.residual == RbfnResidual::FuzzyLinear;
    if (fuzzy) residual_[i] = i < beta_error.size() ? beta_error[i] : 1.0;
  }
}

void RbfnCompensator::evaluate(const CompensatorSample& s, std::span<double> u_R) noexcept {
  // X(k) = [theta_r1, e1, ..., theta_rP, eP] (section 4), in the input units, mapped per input.
  for (std::size_t i = 0; i < p_; ++i) {
    x_[2 * i] = scale_[2 * i] * (unit_[i] * s.reference[i] - offset_[2 * i]);
    x_[2 * i + 1] = scale_[2 * i + 1] * (unit_[i] * s.error[i] - offset_[2 * i + 1]);
  }
  const auto out = net_.evaluate(x_);  // eq. 3 at theta(k)
  for (std::size_t i = 0; i < p_; ++i) u_R[i] = out[i];
}

bool RbfnCompensator::learn(const CompensatorSample& s) noexcept {
  // eq. 10's e_j in the residual reading (R7 of docs/readings.md).
  for (std::size_t i = 0; i < p_; ++i) r_[i] = std::clamp(residual_[i] * s.error[i], -residual_limit_, residual_limit_);
  return !net_.train_lm(r_).non_finite;  // eqs. 10-13
}

}  // namespace armbench::control
