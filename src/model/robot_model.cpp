// The RobotModel's queries and the kinematics of its URDF tree (the URDF is read in urdf_reader.cpp).
#include "model/robot_model.hpp"

namespace armbench::model {

double RobotModel::total_mass() const {
  double m = 0.0;
  for (const auto& l : links) m += l.mass;
  return m;
}

double RobotModel::moving_mass() const {
  double m = 0.0;
  for (std::size_t i = 1; i < links.size(); ++i) m += links[i].mass;
  return m;
}

int RobotModel::link_index(std::string_view n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::joint_index(std::string_view n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

Eigen::Isometry3d joint_motion(const JointSpec& j, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.fixed) return m;
  if (j.kind == JointKind::Prismatic)
    m.translation() = j.axis * q;
  else
    m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  return m;
}

std::vector<Eigen::Isometry3d> link_frames(const RobotModel& model, const std::array<double, kNumJoints>& q) {
  std::vector<double> joint_q(model.joints.size(), 0.0);
  for (std::size_t i = 0; i < kNumJoints; ++i) joint_q[model.actuated[i]] = q[i];
  std::vector<Eigen::Isometry3d> frames(model.links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t li = 1; li < model.links.size(); ++li) {
    const int ji = model.links[li].parent_joint;
    const JointSpec& j = model.joints[ji];
    frames[li] = frames[j.parent_link_index] * j.origin * joint_motion(j, joint_q[ji]);
  }
  return frames;
}

}  // namespace armbench::model
