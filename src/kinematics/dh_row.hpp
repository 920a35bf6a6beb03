#pragma once
// One row of a standard (Paul / Fu et al.) Denavit-Hartenberg table,
//   A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
// with the joint variable added to theta (revolute), d or a (prismatic). The RV-M1's slide is a
// prismatic joint whose variable is a1 (the rail runs along x0), hence the A option.
//
// Inputs : the constant part of the row (SI: m, rad) and which parameter the joint moves.
// Outputs: dh_transform(row, q), the homogeneous transform from frame i-1 to frame i.
#include <Eigen/Geometry>

namespace armbench::kinematics {

enum class DhVariable { Theta, D, A };

struct DhRow {
  double theta = 0.0;  ///< rad, offset added to the joint variable when variable == Theta
  double d = 0.0;      ///< m
  double a = 0.0;      ///< m
  double alpha = 0.0;  ///< rad
  DhVariable variable = DhVariable::Theta;
};

/// A_i(q) = Rz(theta) Tz(d) Tx(a) Rx(alpha), the variable part taken from q (m or rad).
Eigen::Isometry3d dh_transform(const DhRow& row, double q);

}  // namespace armbench::kinematics
