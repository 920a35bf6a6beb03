// The renderer draws the robot where the kinematics says it is: joint origins projected through
// the camera land on robot pixels, the image is not blank, and rendering is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "model/robot_model.hpp"
#include "render/camera.hpp"
#include "render/gl_scene_renderer.hpp"
#include "render/osmesa_surface.hpp"
#include "render/robot_drawing.hpp"

namespace armbench::render {
namespace {

constexpr int kW = 320, kH = 240;

const model::RobotModel& robot_model() {
  static const model::RobotModel m = model::load_urdf(ARMBENCH_TEST_URDF);
  return m;
}

Scene floor_only() {
  Scene s;
  s.floor.z = -0.05;
  return s;
}

Image render_pose(GlSceneRenderer& r, const std::array<double, kNumJoints>& q, const Camera& cam) {
  const RobotDrawing robot(robot_model());
  Scene scene = floor_only();
  robot.append_to(scene, robot.link_frames(q));
  return r.render(scene, cam);
}

std::size_t differing_pixels(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) n += a.pixel(x, y) != b.pixel(x, y);
  return n;
}

// A pose with every joint away from zero, inside the joint ranges (mm, deg).
const std::array<double, kNumJoints> kPose = {120.0, -25.0, 40.0, -35.0, -5.0, 30.0};

TEST(RenderPose, ImageIsNotBlankAndShowsTheRobot) {
  GlSceneRenderer r(osmesa_surface_factory(), kW, kH);
  const Camera cam = default_robot_camera();
  const Image with_robot = render_pose(r, kPose, cam);
  const Image empty = r.render(floor_only(), cam);
  ASSERT_EQ(with_robot.width, kW);
  ASSERT_EQ(with_robot.height, kH);
  // The robot covers a real part of the picture (not a speck, not everything) ...
  const double robot_fraction = static_cast<double>(differing_pixels(with_robot, empty)) / (kW * kH);
  EXPECT_GT(robot_fraction, 0.03);
  EXPECT_LT(robot_fraction, 0.6);
  // ... and it is lit: the robot's pixels span many shades, not one flat colour per link.
  std::set<Rgb> shades;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (with_robot.pixel(x, y) != empty.pixel(x, y)) shades.insert(with_robot.pixel(x, y));
  EXPECT_GT(shades.size(), 30u);
}

TEST(RenderPose, JointOriginsProjectOntoRobotPixels) {
  GlSceneRenderer r(osmesa_surface_factory(), kW, kH);
  const Camera cam = default_robot_camera();
  const RobotDrawing robot(robot_model());
  const auto frames = robot.link_frames(kPose);
  const Image with_robot = render_pose(r, kPose, cam);
  const Image empty = r.render(floor_only(), cam);
  const auto origins = robot.joint_origins(frames);
  std::vector<Eigen::Vector3d> points(origins.begin(), origins.end());
  points.push_back(robot.tool_point(frames));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto px = cam.project(points[i], kW, kH);
    ASSERT_TRUE(px.has_value()) << "point " << i << " is behind the camera";
    const int x = static_cast<int>(px->x()), y = static_cast<int>(px->y());
    ASSERT_TRUE(with_robot.contains(x, y)) << "point " << i << " projects outside the image at " << x << "," << y;
    EXPECT_NE(with_robot.pixel(x, y), empty.pixel(x, y))
        << "joint origin " << i << " at pixel " << x << "," << y << " shows the background, not the robot";
  }
  // Control: a point in free space 0.2 m above the highest joint origin shows the background in
  // both images.
  double top = 0.0;
  for (const auto& p : points) top = std::max(top, p.z());
  const Eigen::Vector3d free_space(points[2].x(), points[2].y(), top + 0.2);
  const auto px = cam.project(free_space, kW, kH);
  ASSERT_TRUE(px.has_value());
  const int x = static_cast<int>(px->x()), y = static_cast<int>(px->y());
  ASSERT_TRUE(with_robot.contains(x, y));
  EXPECT_EQ(with_robot.pixel(x, y), empty.pixel(x, y));
}

TEST(RenderPose, MovingAJointMovesTheRobotPixels) {
  GlSceneRenderer r(osmesa_surface_factory(), kW, kH);
  auto moved = kPose;
  moved[0] += 300.0;  // slide 300 mm along the rail
  const Image a = render_pose(r, kPose, default_robot_camera());
  const Image b = render_pose(r, moved, default_robot_camera());
  EXPECT_GT(differing_pixels(a, b), static_cast<std::size_t>(kW * kH / 50));
}

TEST(RenderPose, TwoRendersOfTheSamePoseAreIdentical) {
  const Camera cam = default_robot_camera();
  GlSceneRenderer r1(osmesa_surface_factory(), kW, kH, 2);
  GlSceneRenderer r2(osmesa_surface_factory(), kW, kH, 2);
  const Image a = render_pose(r1, kPose, cam);
  const Image b = render_pose(r2, kPose, cam);
  const Image c = render_pose(r1, kPose, cam);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, c.rgb);
}

TEST(Camera, TargetProjectsToTheImageCentreAndPointsBehindAreRejected) {
  const Camera cam = default_robot_camera();
  const auto centre = cam.project(cam.target, 640, 480);
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 320.0, 1e-9);
  EXPECT_NEAR(centre->y(), 240.0, 1e-9);
  // Up in the world is up in the image (smaller y).
  const auto above = cam.project(cam.target + Eigen::Vector3d(0, 0, 0.1), 640, 480);
  ASSERT_TRUE(above.has_value());
  EXPECT_LT(above->y(), 240.0);
  EXPECT_FALSE(cam.project(cam.eye - (cam.target - cam.eye), 640, 480).has_value());
}

}  // namespace
}  // namespace armbench::render
