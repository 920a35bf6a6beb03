#pragma once
// Forward kinematics and the geometric Jacobian of a 6-joint serial chain described by a standard
// D-H table plus a tool offset along z6; rvm1_slide() is the RV-M1 on its slide (rvm1_geometry.hpp).
//
// Inputs : joint vector q (SI: m for J1, rad for J2..J6).
// Outputs: D-H frames 0..6 in the world (= D-H frame 0, z up), the flange pose (frame 6), the
//          tool pose / tool point, and the 6x6 geometric Jacobian of the tool point
//          (rows 0-2 linear velocity in m/s, rows 3-5 angular velocity in rad/s, world axes;
//          columns J1..J6).
#include <Eigen/Geometry>
#include <array>

#include "kinematics/dh_row.hpp"
#include "kinematics/joint_vector.hpp"

namespace armbench::kinematics {

class DhKinematics {
 public:
  DhKinematics(const std::array<DhRow, 6>& table, double tool_length);

  /// Paper Table 1 with the interpretation of rvm1_geometry.hpp and the 120 mm hand.
  static DhKinematics rvm1_slide();

  /// D-H frames 0..6 in the world: frames()[0] is the identity (base), frames()[i] = A_1 ... A_i.
  std::array<Eigen::Isometry3d, 7> frames(const JointVector& q) const;
  /// Frame 6 (the flange, URDF link `hand`).
  Eigen::Isometry3d flange_pose(const JointVector& q) const;
  /// Frame 6 translated by the tool length along z6 (URDF link `tool_point`).
  Eigen::Isometry3d tool_pose(const JointVector& q) const;
  Eigen::Vector3d tool_position(const JointVector& q) const;
  /// Geometric Jacobian of the tool point: column i maps qdot_i to (v; omega) in world axes.
  Eigen::Matrix<double, 6, 6> jacobian(const JointVector& q) const;

  const std::array<DhRow, 6>& table() const { return table_; }
  double tool_length() const { return tool_length_; }

 private:
  std::array<DhRow, 6> table_;
  double tool_length_;
};

}  // namespace armbench::kinematics
