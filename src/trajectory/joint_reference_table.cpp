#include "trajectory/joint_reference_table.hpp"

#include <cstdio>
#include <string>

#include "common/units.hpp"
#include "kinematics/dh_kinematics.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "trajectory/sampled_trajectory.hpp"
#include "trajectory/trajectory_error.hpp"

namespace armbench::trajectory {
namespace {

JointReferenceTable allocate(double rate_hz, std::size_t n) {
  JointReferenceTable r;
  r.rate_hz = rate_hz;
  r.t.resize(n);
  r.joints.resize(static_cast<Eigen::Index>(n), 6);
  r.tool_mm.resize(static_cast<Eigen::Index>(n), 3);
  return r;
}

void store(JointReferenceTable& r, std::size_t k, double t, const kinematics::JointVector& q_si,
           const Eigen::Vector3d& tool_m) {
  const auto row = static_cast<Eigen::Index>(k);
  r.t[k] = t;
  double qc[6];
  units::joints_to_controller(std::span<const double>(q_si.data(), 6), std::span<double>(qc, 6));
  for (int j = 0; j < 6; ++j) r.joints(row, j) = qc[j];
  for (int j = 0; j < 3; ++j) r.tool_mm(row, j) = units::mm_from_m(tool_m[j]);
}

}  // namespace

JointReferenceTable sample_through_ik(const CartesianPolyline& path, double rate_hz, double duration,
                                      const kinematics::JointLimits& limits, double q6) {
  const std::size_t n = sample_count(rate_hz, duration);
  JointReferenceTable r = allocate(rate_hz, n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = sample_time(k, rate_hz);
    const Eigen::Vector3d p = path.position(t);
    auto sol = kinematics::try_solve_ik(p, limits, q6);
    if (const auto* why = std::get_if<std::string>(&sol)) {
      char head[96];
      std::snprintf(head, sizeof head, "Cartesian path sample %zu at t = %.4f s: ", k, t);
      throw kinematics::UnreachableError(head + *why);
    }
    store(r, k, t, std::get<kinematics::JointVector>(sol), p);
  }
  return r;
}

JointReferenceTable sample_joint_path(const CubicViaPath& joint_path, double rate_hz, double duration) {
  if (joint_path.dimension() != 6)
    throw TrajectoryError("joint reference: the joint path has dimension " + std::to_string(joint_path.dimension()) +
                          ", the robot has 6 joints");
  const std::size_t n = sample_count(rate_hz, duration);
  JointReferenceTable r = allocate(rate_hz, n);
  const auto fk = kinematics::DhKinematics::rvm1_slide();
  for (std::size_t k = 0; k < n; ++k) {
    const double t = sample_time(k, rate_hz);
    const Eigen::VectorXd qc = joint_path.position(t);
    kinematics::JointVector q;
    units::joints_to_si(std::span<const double>(qc.data(), 6), std::span<double>(q.data(), 6));
    store(r, k, t, q, fk.tool_position(q));
  }
  return r;
}

}  // namespace armbench::trajectory
