// `armbench fk q1 q2 q3 q4 q5 q6`: forward kinematics of the D-H model (kinematics README).
//
// Inputs : six joint values in controller units (J1 mm, J2..J6 deg); negative values are fine
//          (`armbench fk -430 60.83 57.84 -1.55 -56.28 0`).
// Outputs: first line the tool-point position `x y z` in mm, numbers only, separated by spaces;
//          then labelled lines: the flange position (mm) and the tool axis (unit vector, world).
// Errors : wrong count, non-numbers, NaN, infinities or |q| > 1e6 are usage errors (exit 1).
#include <cstdio>
#include <vector>

#include "app/cli_validators.hpp"
#include "app/command_registry.hpp"
#include "common/units.hpp"
#include "kinematics/dh_kinematics.hpp"

namespace armbench::app {
namespace {

std::function<int()> setup_fk(CLI::App& root) {
  auto values = std::make_shared<std::vector<double>>();
  CLI::App* sub = root.add_subcommand("fk", "Forward kinematics: tool point (mm) for joints q1..q6 (mm, deg)");
  sub->add_option("q", *values, "q1 (mm) q2 q3 q4 q5 q6 (deg)")->expected(6)->required()->check(finite_number());
  return [values]() {
    kinematics::JointVector q;
    units::joints_to_si(*values, std::span<double>(q.data(), 6));
    const auto fk = kinematics::DhKinematics::rvm1_slide();
    const Eigen::Isometry3d tool = fk.tool_pose(q);
    const Eigen::Vector3d flange = fk.flange_pose(q).translation();
    std::printf("%.6f %.6f %.6f\n", units::mm_from_m(tool.translation().x()), units::mm_from_m(tool.translation().y()),
                units::mm_from_m(tool.translation().z()));
    std::printf("flange_mm %.6f %.6f %.6f\n", units::mm_from_m(flange.x()), units::mm_from_m(flange.y()),
                units::mm_from_m(flange.z()));
    const Eigen::Vector3d axis = tool.rotation().col(2);
    std::printf("tool_axis %.9f %.9f %.9f\n", axis.x(), axis.y(), axis.z());
    return 0;
  };
}

}  // namespace

std::function<int()> add_fk_command(CLI::App& root) { return setup_fk(root); }

}  // namespace armbench::app
