#pragma once
// A Cartesian path of straight segments between corner points (a single segment for the paper's
// Case 2 point-to-point move, four for the Case 3 square), each traversed rest to rest with the
// cubic timing law s(tau) = 3 tau^2 - 2 tau^3 (cubic_timing.hpp). The tool stops at every corner
// (no blend): each segment's position stays exactly on its straight line and the corners are met
// at their times. Before the first corner time the path holds the first corner, after the last it
// holds the last.
//
// Inputs : corners (world frame, m) and their arrival times (strictly increasing, s).
// Outputs: tool position and velocity (m, m/s) at any time t.
// Errors : TrajectoryError for bad input.
#include <Eigen/Core>
#include <vector>

namespace armbench::trajectory {

class CartesianPolyline {
 public:
  CartesianPolyline(std::vector<Eigen::Vector3d> corners, std::vector<double> times);

  /// Corners visited one after the other, `segment_duration` per segment, starting at t0.
  static CartesianPolyline uniform(std::vector<Eigen::Vector3d> corners, double t0, double segment_duration);

  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }
  const std::vector<Eigen::Vector3d>& corners() const { return corners_; }
  const std::vector<double>& times() const { return times_; }

  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;

 private:
  std::size_t segment(double t) const;
  std::vector<Eigen::Vector3d> corners_;
  std::vector<double> times_;
};

}  // namespace armbench::trajectory
