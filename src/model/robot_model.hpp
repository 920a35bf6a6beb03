#pragma once
// The immutable description of the robot, read once from the URDF (urdfdom) and the actuator
// YAML, in SI units. Everything downstream (plant, renderer, IK limits, CLI) reads this; nobody
// re-parses the files.
//
// Inputs : models/rvm1_slide.urdf, models/rvm1_slide.actuators.yaml
// Outputs: RobotModel (links with inertia and visual/collision primitives, the six actuated joints
//          J1..J6 in order, fixed joints), ActuatorSet (one ActuatorSpec per actuated joint).
// Errors : ConfigError naming file, field (URDF element path or YAML key) and value. Only regular
//          files are read (at most 16 MiB for a URDF), and XML nesting beyond 64 elements is refused
//          before urdfdom parses (its recursive parser would overflow the stack).
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "common/robot_layout.hpp"

namespace armbench::model {

struct Primitive {
  enum class Shape { Box, Cylinder, Sphere } shape = Shape::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: x y z; cylinder: radius, length, 0; sphere: radius
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

struct LinkSpec {
  std::string name;
  double mass = 0.0;                                                  ///< kg
  Eigen::Isometry3d inertial_origin = Eigen::Isometry3d::Identity();  ///< COM frame in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();                  ///< kg m^2 about the COM, inertial_origin axes
  std::vector<Primitive> visuals;
  std::vector<Primitive> collisions;
  int parent_joint = -1;  ///< index into RobotModel::joints, -1 for the root link
};

struct JointSpec {
  std::string name;
  bool fixed = false;
  JointKind kind = JointKind::Revolute;  ///< meaningful when !fixed
  std::string parent_link, child_link;
  int parent_link_index = -1, child_link_index = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< child joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< unit, in the joint frame
  double lower = 0.0, upper = 0.0;                           ///< m or rad
  double velocity_limit = 0.0;                               ///< m/s or rad/s
  double effort_limit = 0.0;                                 ///< N or N m
};

struct RobotModel {
  std::string source_file;
  std::string name;
  std::vector<LinkSpec> links;             ///< links[0] is the root; parents precede children
  std::vector<JointSpec> joints;           ///< every URDF joint, fixed ones included
  std::array<int, kNumJoints> actuated{};  ///< indices into joints of J1..J6, in order

  const JointSpec& actuated_joint(std::size_t i) const { return joints[actuated[i]]; }
  double total_mass() const;                    ///< every link with an <inertial> (base_link, the fixed rail, has none)
  double moving_mass() const;                   ///< every link but the root (carriage + arm)
  int link_index(std::string_view name) const;  ///< -1 when absent
  int joint_index(std::string_view name) const;  ///< -1 when absent
};

/// URDF names of the actuated joints J1..J6, in order (the shared D-H interpretation).
inline constexpr std::array<std::string_view, kNumJoints> kActuatedJointNames = {"slide", "waist",       "shoulder",
                                                                                 "elbow", "wrist_pitch", "wrist_roll"};

/// Parses and validates the URDF: malformed XML, a missing J1..J6 joint, a negative mass, an
/// inertia that is not positive definite or breaks the triangle inequality are ConfigErrors.
RobotModel load_urdf(const std::string& path);

/// The motion a joint adds between its origin frame and its child link frame at position q
/// (m along the axis for a prismatic joint, rad about it for a revolute one; identity if fixed).
Eigen::Isometry3d joint_motion(const JointSpec& joint, double q);

/// World transforms of every link frame (URDF link frames, not COM frames) at joint positions
/// q (SI: m, rad; J1..J6). Pure kinematics of the URDF tree, used by tests and the renderer.
std::vector<Eigen::Isometry3d> link_frames(const RobotModel& model, const std::array<double, kNumJoints>& q);

}  // namespace armbench::model
