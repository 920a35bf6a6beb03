#pragma once
// A pinhole camera: look-at view and OpenGL perspective projection, plus the projection of a
// world point to pixel coordinates (used by the tests to find the robot's joints in an image).
//
// Inputs : eye, target, up (world, m; world = D-H frame 0, z up), vertical field of view (deg),
//          near/far clip distances (m), image size (for the aspect ratio and pixel mapping).
// Outputs: 4x4 view and projection matrices (column-major, as glLoadMatrixd wants), pixel
//          coordinates with (0, 0) at the top-left corner of the top-left pixel.
#include <Eigen/Geometry>
#include <optional>

namespace armbench::render {

struct Camera {
  Eigen::Vector3d eye{-0.55, -1.75, 0.95};
  Eigen::Vector3d target{0.32, -0.18, 0.24};
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y_deg = 36.0;
  double near_m = 0.05;
  double far_m = 20.0;

  Eigen::Matrix4d view_matrix() const;
  Eigen::Matrix4d projection_matrix(double aspect) const;

  /// Pixel position (x right, y down) of a world point, or nullopt when it is behind the camera
  /// or outside the near/far range.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world, int width, int height) const;
};

/// The documented default view: from the front-left (x -0.55, y -1.75, z 0.95 m), above,
/// looking at (0.32, -0.18, 0.24) m with a 36 deg vertical field of view. The whole 1.4 m rail
/// (base_link, x -0.4..1.0 m) is in the picture, and the arm, which reaches toward -y and +x
/// from the waist in Cases 2 and 3, is seen side-on with the Case 3 square beyond the hand.
Camera default_robot_camera();

/// A view square-on to the vertical plane y = plane_y (the Case 3 square), looking along +y
/// from the working side, centred on `centre`, far enough to show `half_extent` m around it.
Camera plane_camera(const Eigen::Vector3d& centre, double half_extent, double fov_y_deg = 25.0);

}  // namespace armbench::render
