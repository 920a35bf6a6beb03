#include "experiment/reference.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "common/strict_yaml.hpp"
#include "common/units.hpp"
#include "kinematics/dh_kinematics.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "trajectory/cartesian_polyline.hpp"
#include "trajectory/cubic_via_path.hpp"
#include "trajectory/joint_reference_table.hpp"
#include "trajectory/sampled_trajectory.hpp"
#include "trajectory/tool_point_joint_path.hpp"
#include "trajectory/trajectory_error.hpp"

namespace armbench::experiment {

namespace {

Eigen::Vector3d metres(const std::array<double, 3>& mm) {
  return {units::m_from_mm(mm[0]), units::m_from_mm(mm[1]), units::m_from_mm(mm[2])};
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

/// The node errors should point at: trajectory.<field> (or trajectory itself).
YamlNode trajectory_node(const CaseConfig& cfg, const char* field) {
  const YamlNode root = YamlNode::load_file(cfg.file.string());
  const YamlNode t = root.at("trajectory");
  return (field != nullptr && t.has(field)) ? t.at(field) : t;
}

kinematics::JointVector ik_or_throw(const CaseConfig& cfg, const std::array<double, 3>& p_mm,
                                    const kinematics::JointLimits& limits, const char* field) {
  auto r = kinematics::try_solve_ik(metres(p_mm), limits);
  if (auto* err = std::get_if<std::string>(&r)) {
    throw trajectory_node(cfg, field)
        .error("point (" + fmt(p_mm[0]) + ", " + fmt(p_mm[1]) + ", " + fmt(p_mm[2]) + ") mm is unreachable: " + *err);
  }
  return std::get<kinematics::JointVector>(r);
}

// "trajectory leaves the joint limits: J<j> = q u at t = t s (limits lo .. hi u)", in controller units.
std::string limits_message(std::size_t j, double q, double t, double lo, double hi) {
  const std::string u(units::controller_unit_name(kJointKinds[j]));
  return "trajectory leaves the joint limits: " + std::string(kJointLabels[j]) + " = " + fmt(q) + " " + u +
         " at t = " + fmt(t) + " s (limits " + fmt(lo) + " .. " + fmt(hi) + " " + u + ")";
}

void check_limits(const CaseConfig& cfg, const ReferenceTable& ref, const kinematics::JointLimits& limits,
                  const char* field) {
  for (std::size_t k = 0; k < ref.size(); ++k) {
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      const double lo = units::to_controller(kJointKinds[j], limits.lower[static_cast<Eigen::Index>(j)]);
      const double hi = units::to_controller(kJointKinds[j], limits.upper[static_cast<Eigen::Index>(j)]);
      const double q = ref.joints[k][j];
      if (q < lo - 1e-9 || q > hi + 1e-9)
        throw trajectory_node(cfg, field).error(limits_message(j, q, ref.t[k], lo, hi));
    }
  }
}

ReferenceTable joint_sine(const CaseConfig& cfg, const kinematics::JointLimits& limits) {
  const TrajectorySpec& s = cfg.trajectory;
  const kinematics::JointVector qc_si = ik_or_throw(cfg, s.centre_tool_mm, limits, "centre_tool_mm");
  std::array<double, kNumJoints> qc{};
  units::joints_to_controller(std::span<const double>(qc_si.data(), kNumJoints), qc);
  std::vector<double> times;
  std::vector<Eigen::VectorXd> points;
  for (int m = 0; m <= 4; ++m) {
    Eigen::VectorXd p(kNumJoints);
    // Five points on one period of the sine: centre, +A, centre, -A, centre (sin exactly 0, +-1).
    static constexpr double kSine[5] = {0.0, 1.0, 0.0, -1.0, 0.0};
    for (std::size_t j = 0; j < kNumJoints; ++j) p[static_cast<Eigen::Index>(j)] = qc[j] + s.amplitude[j] * kSine[m];
    times.push_back(s.period_s * m / 4.0);
    points.push_back(p);
  }
  const trajectory::CubicViaPath path(times, points);
  const trajectory::SampledTrajectory sampled = trajectory::sample(path, cfg.control_rate_hz, s.period_s + s.hold_s);
  ReferenceTable ref;
  ref.rate_hz = cfg.control_rate_hz;
  ref.t = sampled.t;
  ref.joints.resize(ref.t.size());
  for (std::size_t k = 0; k < ref.t.size(); ++k)
    for (std::size_t j = 0; j < kNumJoints; ++j)
      ref.joints[k][j] = sampled.values(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j));
  check_limits(cfg, ref, limits, "amplitude");
  return ref;
}

ReferenceTable from_table(const CaseConfig& cfg, const trajectory::JointReferenceTable& r,
                          const kinematics::JointLimits& limits) {
  ReferenceTable ref;
  ref.rate_hz = cfg.control_rate_hz;
  ref.t = r.t;
  ref.cartesian = true;
  ref.joints.resize(ref.t.size());
  ref.tool_mm.resize(ref.t.size());
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    for (std::size_t j = 0; j < kNumJoints; ++j) ref.joints[k][j] = r.joints(row, static_cast<Eigen::Index>(j));
    for (std::size_t a = 0; a < 3; ++a) ref.tool_mm[k][a] = r.tool_mm(row, static_cast<Eigen::Index>(a));
  }
  check_limits(cfg, ref, limits, nullptr);
  return ref;
}

trajectory::JointReferenceTable through_ik(const CaseConfig& cfg, const trajectory::CartesianPolyline& path,
                                           double duration, const kinematics::JointLimits& limits) {
  try {
    return trajectory::sample_through_ik(path, cfg.control_rate_hz, duration, limits);
  } catch (const kinematics::UnreachableError& e) {
    throw trajectory_node(cfg, nullptr).error(std::string("path is unreachable: ") + e.what());
  }
}

}  // namespace

kinematics::JointLimits joint_limits_from_model(const model::RobotModel& m) {
  kinematics::JointLimits l;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    l.lower[static_cast<Eigen::Index>(i)] = m.actuated_joint(i).lower;
    l.upper[static_cast<Eigen::Index>(i)] = m.actuated_joint(i).upper;
  }
  return l;
}

ReferenceTable make_reference(const CaseConfig& cfg, const kinematics::JointLimits& limits) {
  const TrajectorySpec& s = cfg.trajectory;
  try {
    switch (s.kind) {
      case TrajectoryKind::JointSine:
        return joint_sine(cfg, limits);
      case TrajectoryKind::PointToPoint: {
        ik_or_throw(cfg, s.start_mm, limits, "start_mm");
        ik_or_throw(cfg, s.end_mm, limits, "end_mm");
        const double duration = s.move_s + s.hold_s;
        if (s.cartesian_line) {
          const auto path =
              trajectory::CartesianPolyline::uniform({metres(s.start_mm), metres(s.end_mm)}, 0.0, s.move_s);
          return from_table(cfg, through_ik(cfg, path, duration, limits), limits);
        }
        const auto path = trajectory::joint_cubic_through_tool_points({0.0, s.move_s},
                                                                      {metres(s.start_mm), metres(s.end_mm)}, limits);
        return from_table(cfg, trajectory::sample_joint_path(path, cfg.control_rate_hz, duration), limits);
      }
      case TrajectoryKind::Polyline: {
        std::vector<Eigen::Vector3d> corners;
        for (const auto& c : s.corners_mm) {
          ik_or_throw(cfg, c, limits, "corners_mm");
          corners.push_back(metres(c));
        }
        if (s.closed) corners.push_back(corners.front());
        const auto path = trajectory::CartesianPolyline::uniform(corners, 0.0, s.segment_s);
        return from_table(cfg, through_ik(cfg, path, path.end_time() + s.hold_s, limits), limits);
      }
    }
  } catch (const kinematics::UnreachableError& e) {
    // The message already reads "unreachable: tool target (...) mm: <condition>".
    throw trajectory_node(cfg, nullptr).error(e.what());
  } catch (const trajectory::TrajectoryError& e) {
    throw trajectory_node(cfg, nullptr).error(std::string("invalid trajectory: ") + e.what());
  }
  throw trajectory_node(cfg, "kind").error("unknown trajectory kind");
}

CartesianSample tool_point_mm(const JointSample& q_controller) {
  static const kinematics::DhKinematics kin = kinematics::DhKinematics::rvm1_slide();
  kinematics::JointVector q;
  units::joints_to_si(q_controller, std::span<double>(q.data(), kNumJoints));
  const Eigen::Vector3d p = kin.tool_position(q);
  return {units::mm_from_m(p.x()), units::mm_from_m(p.y()), units::mm_from_m(p.z())};
}

}  // namespace armbench::experiment
