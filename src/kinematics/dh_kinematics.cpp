#include "kinematics/dh_kinematics.hpp"

#include "kinematics/rvm1_geometry.hpp"

namespace armbench::kinematics {

DhKinematics::DhKinematics(const std::array<DhRow, 6>& table, double tool_length)
    : table_(table), tool_length_(tool_length) {}

DhKinematics DhKinematics::rvm1_slide() { return DhKinematics(rvm1::kDhTable, rvm1::kToolLength); }

std::array<Eigen::Isometry3d, 7> DhKinematics::frames(const JointVector& q) const {
  std::array<Eigen::Isometry3d, 7> f;
  f[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) f[i + 1] = f[i] * dh_transform(table_[i], q[i]);
  return f;
}

Eigen::Isometry3d DhKinematics::flange_pose(const JointVector& q) const { return frames(q)[6]; }

Eigen::Isometry3d DhKinematics::tool_pose(const JointVector& q) const {
  return flange_pose(q) * Eigen::Translation3d(0.0, 0.0, tool_length_);
}

Eigen::Vector3d DhKinematics::tool_position(const JointVector& q) const { return tool_pose(q).translation(); }

Eigen::Matrix<double, 6, 6> DhKinematics::jacobian(const JointVector& q) const {
  const auto f = frames(q);
  const Eigen::Vector3d p = (f[6] * Eigen::Translation3d(0.0, 0.0, tool_length_)).translation();
  Eigen::Matrix<double, 6, 6> j;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d z = f[i].rotation().col(2);  // axis z_{i-1} of the joint's base frame
    switch (table_[i].variable) {
      case DhVariable::Theta:  // revolute about z_{i-1}
        j.block<3, 1>(0, i) = z.cross(p - f[i].translation());
        j.block<3, 1>(3, i) = z;
        break;
      case DhVariable::D:  // prismatic along z_{i-1}
        j.block<3, 1>(0, i) = z;
        j.block<3, 1>(3, i).setZero();
        break;
      case DhVariable::A:  // prismatic along x_i (Tx(a) acts after Rz(theta); Rx keeps x)
        j.block<3, 1>(0, i) = f[i + 1].rotation().col(0);
        j.block<3, 1>(3, i).setZero();
        break;
    }
  }
  return j;
}

}  // namespace armbench::kinematics
