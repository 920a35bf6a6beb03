#pragma once
// The joint vector of the RV-M1 on its slide in SI units (J1 slide in m, J2..J6 in rad), the
// currency of the kinematics layer. Conversion to controller units (mm, deg) happens only through
// common/units.hpp at the layer boundary.
#include <Eigen/Core>

namespace armbench::kinematics {

using JointVector = Eigen::Matrix<double, 6, 1>;

}  // namespace armbench::kinematics
