#pragma once
// Joint-space cubic polynomial trajectory through via points (paper Section 2: "the joint-space
// trajectory for a cubic interpolation polynomial"), unit-agnostic and of any dimension (the runner
// feeds mm / degrees). Each segment between consecutive vias is a cubic (Hermite form) matching the
// two via positions and the velocities chosen at them; the end velocities are zero, so the
// path is C1 and starts and ends at rest. Two documented rules choose the interior velocities:
//  - Spline (default): the C2 cubic spline with clamped zero end velocities (acceleration
//    continuous too), from the tridiagonal system
//      v_{i-1}/h_{i-1} + 2 v_i (1/h_{i-1} + 1/h_i) + v_{i+1}/h_i = 3 (D_{i-1}/h_{i-1}^2 + D_i/h_i^2),
//    h_i = t_{i+1} - t_i, D_i = p_{i+1} - p_i.
//  - Heuristic: Craig's rule (Introduction to Robotics, Sec. 7.3): v_i = 0 where the neighbouring
//    segment slopes change sign (or one is zero), else their average (C1 only).
// Before the first via the path holds the first point, after the last it holds the last point.
//
// Inputs : via times (strictly increasing, s), via positions (equal dimension, finite), the rule.
// Outputs: position, velocity, acceleration at any time t (units per s, per s^2).
// Errors : TrajectoryError for bad input.
#include <Eigen/Core>
#include <vector>

namespace armbench::trajectory {

enum class ViaVelocityRule { Spline, Heuristic };

class CubicViaPath {
 public:
  CubicViaPath(std::vector<double> times, std::vector<Eigen::VectorXd> points,
               ViaVelocityRule rule = ViaVelocityRule::Spline);

  Eigen::Index dimension() const { return points_.front().size(); }
  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<Eigen::VectorXd>& points() const { return points_; }
  /// The velocity chosen at each via (zero at both ends).
  const std::vector<Eigen::VectorXd>& via_velocities() const { return velocities_; }

  Eigen::VectorXd position(double t) const;
  Eigen::VectorXd velocity(double t) const;
  Eigen::VectorXd acceleration(double t) const;

 private:
  struct Local {
    std::size_t seg;
    double h, tau;
  };
  Local locate(double t) const;
  std::vector<double> times_;
  std::vector<Eigen::VectorXd> points_;
  std::vector<Eigen::VectorXd> velocities_;
};

/// Rest-to-rest cubic from `start` to `goal` over [t0, t0 + duration]: s(tau) = 3 tau^2 - 2 tau^3.
CubicViaPath cubic_point_to_point(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, double t0,
                                  double duration);

}  // namespace armbench::trajectory
