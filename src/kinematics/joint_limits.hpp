#pragma once
// Joint position ranges used by the inverse kinematics (SI: m for J1, rad for J2..J6).
//
// Inputs : lower/upper bounds per joint (from the URDF via model::load_urdf, or rvm1::default_limits()).
// Outputs: the first violated joint, if any, for error messages.
#include <optional>

#include "kinematics/joint_vector.hpp"

namespace armbench::kinematics {

struct JointLimits {
  JointVector lower = JointVector::Constant(-1e300);
  JointVector upper = JointVector::Constant(1e300);

  /// Index of the first joint outside [lower, upper] (tolerance `slack`, SI), or nullopt.
  std::optional<int> first_violation(const JointVector& q, double slack = 1e-12) const {
    for (int i = 0; i < 6; ++i)
      if (q[i] < lower[i] - slack || q[i] > upper[i] + slack) return i;
    return std::nullopt;
  }
};

}  // namespace armbench::kinematics
