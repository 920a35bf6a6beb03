// `armbench ik x y z [--q6 DEG] [--urdf PATH]`: inverse kinematics of the tool point under the
// wrist constraint (tool horizontal) and the slide rule (kinematics README), elbow up.
//
// Inputs : tool-point position in mm (negative values are fine: `armbench ik 300 -240 300`);
//          --q6 wrist roll in deg (default 0); --urdf the model whose joint ranges bound the
//          solution (default models/rvm1_slide.urdf, else the installed copy).
// Outputs: first line the joints `q1 q2 q3 q4 q5 q6` (J1 mm, J2..J6 deg), numbers only;
//          then the forward-kinematics check (distance of FK(q) from the target, mm).
// Errors : an unreachable target prints "unreachable: <which condition, values>" on stderr and
//          exits 1; a bad URDF is a ConfigError (armbench: error: ..., exit 2).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include "app/cli_validators.hpp"
#include "app/command_registry.hpp"
#include "common/units.hpp"
#include "kinematics/dh_kinematics.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "kinematics/rvm1_geometry.hpp"
#ifdef ARMBENCH_MODELS_INSTALL_DIR  // defined by armbench_model: the URDF loader is linked
#include "model/robot_model.hpp"
#endif

namespace armbench::app {
namespace {

struct IkArgs {
  std::vector<double> xyz;
  double q6_deg = 0.0;
  std::string urdf = "models/rvm1_slide.urdf";
  bool urdf_given = false;
};

kinematics::JointLimits limits_for(const IkArgs& a) {
#ifdef ARMBENCH_MODELS_INSTALL_DIR
  std::string path = a.urdf;
  if (!a.urdf_given && !std::filesystem::exists(path)) {
    const std::string installed = std::string(ARMBENCH_MODELS_INSTALL_DIR) + "/rvm1_slide.urdf";
    if (std::filesystem::exists(installed)) path = installed;
  }
  const model::RobotModel m = model::load_urdf(path);
  kinematics::JointLimits l;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    l.lower[static_cast<Eigen::Index>(i)] = m.actuated_joint(i).lower;
    l.upper[static_cast<Eigen::Index>(i)] = m.actuated_joint(i).upper;
  }
  return l;
#else
  if (a.urdf_given) throw std::runtime_error("--urdf: this build has no URDF loader (armbench_model)");
  return kinematics::rvm1_default_limits();
#endif
}

std::function<int()> setup_ik(CLI::App& root) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* sub = root.add_subcommand(
      "ik", "Inverse kinematics: joints q1..q6 (mm, deg) for a tool point x y z (mm), tool horizontal");
  sub->add_option("xyz", args->xyz, "tool point x y z (mm)")->expected(3)->required()->check(finite_number());
  sub->add_option("--q6", args->q6_deg, "wrist roll (deg)")->capture_default_str()->check(finite_number());
  sub->add_option("--urdf", args->urdf, "URDF whose joint ranges bound the solution")
      ->capture_default_str()
      ->each([args](const std::string&) { args->urdf_given = true; });
  return [args]() {
    const kinematics::JointLimits limits = limits_for(*args);
    const Eigen::Vector3d p(units::m_from_mm(args->xyz[0]), units::m_from_mm(args->xyz[1]),
                            units::m_from_mm(args->xyz[2]));
    auto sol = kinematics::try_solve_ik(p, limits, units::rad_from_deg(args->q6_deg));
    if (const auto* why = std::get_if<std::string>(&sol)) {
      std::cerr << *why << "\n";  // "unreachable: tool target (...) mm: <condition>"
      return 1;
    }
    const kinematics::JointVector& q = std::get<kinematics::JointVector>(sol);
    double qc[kNumJoints];
    units::joints_to_controller(std::span<const double>(q.data(), kNumJoints), qc);
    std::printf("%.6f %.6f %.6f %.6f %.6f %.6f\n", qc[0], qc[1], qc[2], qc[3], qc[4], qc[5]);
    const double err = (kinematics::DhKinematics::rvm1_slide().tool_position(q) - p).norm();
    std::printf("fk_check_mm %.3e\n", units::mm_from_m(err));
    return 0;
  };
}

}  // namespace

std::function<int()> add_ik_command(CLI::App& root) { return setup_ik(root); }

}  // namespace armbench::app
