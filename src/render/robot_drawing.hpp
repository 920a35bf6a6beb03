#pragma once
// The robot as drawable solids: one mesh per URDF visual primitive (box, cylinder, sphere),
// built once from the immutable RobotModel, posed per frame with model::link_frames.
//
// Inputs : RobotModel (visual primitives, colours from the URDF materials); per pose the joint
//          positions J1..J6 in controller units (mm / deg) or SI link frames.
// Outputs: Solids appended to a Scene; world positions of the joint origins and the tool point
//          (for tests and tool paths).
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "model/robot_model.hpp"
#include "render/scene.hpp"

namespace armbench::render {

class RobotDrawing {
 public:
  explicit RobotDrawing(const model::RobotModel& model);

  /// World frames of every URDF link at joint positions q (mm for J1, deg for J2..J6).
  std::vector<Eigen::Isometry3d> link_frames(const std::array<double, kNumJoints>& q_controller) const;

  /// Appends the robot's solids at these link frames (from link_frames()).
  void append_to(Scene& scene, const std::vector<Eigen::Isometry3d>& frames) const;

  /// World positions of the child-link frame origins of the six actuated joints (J1..J6).
  std::array<Eigen::Vector3d, kNumJoints> joint_origins(const std::vector<Eigen::Isometry3d>& frames) const;

  /// World position of the tool point (URDF link `tool_point`, or the last link if absent), m.
  Eigen::Vector3d tool_point(const std::vector<Eigen::Isometry3d>& frames) const;

  const model::RobotModel& model() const { return *model_; }

 private:
  struct Part {
    int link = 0;
    Eigen::Isometry3d origin;  ///< primitive in the link frame
    std::shared_ptr<const Mesh> mesh;
    Eigen::Vector4f rgba;
  };
  const model::RobotModel* model_;
  std::vector<Part> parts_;
  int tool_link_ = -1;
};

}  // namespace armbench::render
