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
  Eigen::Vector3d eye{1.55, -1.75, 1.05};
  Eigen::Vector3d target{0.30, -0.18, 0.28};
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y_deg = 35.0;
  double near_m = 0.05;
  double far_m = 20.0;

  Eigen::Matrix4d view_matrix() const;
  Eigen::Matrix4d projection_matrix(double aspect) const;

  /// Pixel position (x right, y down) of a world point, or nullopt when it is behind the camera
  /// or outside the near/far range.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world, int width, int height) const;
};

/// The documented default view: from the front-right, above, looking at the robot and the
/// whole 1 m slide rail (x 0.3 +- 0.5 m at q1 = +-500 mm); the robot's working side (y < 0)
/// faces the camera.
Camera default_robot_camera();

/// A view square-on to the vertical plane y = plane_y (the Case 3 square), looking along +y
/// from the working side, centred on `centre`, far enough to show `half_extent` m around it.
Camera plane_camera(const Eigen::Vector3d& centre, double half_extent, double fov_y_deg = 25.0);

}  // namespace armbench::render
