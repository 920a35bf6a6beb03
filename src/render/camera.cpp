#include "render/camera.hpp"

#include <cmath>
#include <numbers>

#include "render/render_error.hpp"

namespace armbench::render {

Eigen::Matrix4d Camera::view_matrix() const {
  // gluLookAt: rows of the rotation are the camera's right, up and back axes.
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = s.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -s.dot(eye);
  v(1, 3) = -u.dot(eye);
  v(2, 3) = f.dot(eye);
  return v;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  // gluPerspective.
  const double f = 1.0 / std::tan(fov_y_deg * std::numbers::pi / 360.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far_m + near_m) / (near_m - far_m);
  p(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world, int width, int height) const {
  const Eigen::Vector4d clip =
      projection_matrix(static_cast<double>(width) / height) * view_matrix() * world.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1.0 || ndc.z() > 1.0) return std::nullopt;
  return Eigen::Vector2d((ndc.x() + 1.0) * 0.5 * width, (1.0 - ndc.y()) * 0.5 * height);
}

Camera default_robot_camera() { return Camera{}; }

Camera plane_camera(const Eigen::Vector3d& centre, double half_extent, double fov_y_deg) {
  if (!(half_extent > 0.0)) throw RenderError("plane_camera: half extent must be positive");
  Camera cam;
  cam.fov_y_deg = fov_y_deg;
  const double distance = half_extent / std::tan(fov_y_deg * std::numbers::pi / 360.0);
  cam.target = centre;
  cam.eye = centre - Eigen::Vector3d(0.0, distance, 0.0);  // on the working side (more negative y)
  cam.up = Eigen::Vector3d::UnitZ();
  return cam;
}

}  // namespace armbench::render
