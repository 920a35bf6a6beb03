#include "control/pid_joint.hpp"

#include <algorithm>

namespace armbench::control {

double PidJoint::update(double e, double voltage_min, double voltage_max) noexcept {
  const double de = has_prev_ ? e - e_prev_ : 0.0;
  const double tau = g_.derivative_filter_tau;
  derivative_ = (tau * derivative_ + g_.kd * de) / (tau + T_);
  const double p = g_.kp * e;
  const double integral_new = std::clamp(integral_ + g_.ki * T_ * e, -g_.integral_limit, g_.integral_limit);
  const double u_try = p + integral_new + derivative_;
  const bool winding_up = (u_try > voltage_max && e > 0.0) || (u_try < voltage_min && e < 0.0);
  if (!winding_up) integral_ = integral_new;
  e_prev_ = e;
  has_prev_ = true;
  return p + integral_ + derivative_;
}

}  // namespace armbench::control
