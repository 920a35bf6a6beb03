// `armbench model [URDF]`: prints the robot model read from the URDF.
//
// Inputs : URDF path; default models/rvm1_slide.urdf relative to the current directory, falling
//          back to the installed copy (ARMBENCH_MODELS_INSTALL_DIR, set by src/model/CMakeLists.txt).
// Outputs: the six actuated joints (name, type, limits and speed limit in mm or deg), every link's
//          mass, the moving mass (carriage + arm) and the total mass (rail included).
// Errors : a bad URDF is a ConfigError (file, field, value) -> "armbench: error: ..." exit 2.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/command_registry.hpp"
#include "common/units.hpp"
#include "model/robot_model.hpp"

namespace armbench::app {
namespace {

std::string default_urdf() {
  std::string local = "models/rvm1_slide.urdf";
  if (std::filesystem::exists(local)) return local;
#ifdef ARMBENCH_MODELS_INSTALL_DIR
  std::string installed = std::string(ARMBENCH_MODELS_INSTALL_DIR) + "/rvm1_slide.urdf";
  if (std::filesystem::exists(installed)) return installed;
#endif
  throw std::runtime_error("no URDF given, none at ./" + local
#ifdef ARMBENCH_MODELS_INSTALL_DIR
                           + " nor at " ARMBENCH_MODELS_INSTALL_DIR "/rvm1_slide.urdf"
#endif
  );
}

std::function<int()> setup_model(CLI::App& root) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = root.add_subcommand("model", "Print the robot model: joints, limits, link masses, total mass");
  sub->add_option("urdf", *path, "URDF file (default: models/rvm1_slide.urdf, else the installed copy)");
  return [path]() {
    const std::string file = path->empty() ? default_urdf() : *path;
    const model::RobotModel m = model::load_urdf(file);
    std::printf("model %s (%s)\n", m.name.c_str(), file.c_str());
    std::printf("joints:\n");
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const auto& j = m.actuated_joint(i);
      const auto unit = units::controller_unit_name(j.kind);
      std::printf("  %s %-12s %-9s range %9.3f .. %8.3f %s  speed %7.2f %s/s  effort %6.1f %s\n",
                  std::string(kJointLabels[i]).c_str(), j.name.c_str(),
                  j.kind == JointKind::Prismatic ? "prismatic" : "revolute", units::to_controller(j.kind, j.lower),
                  units::to_controller(j.kind, j.upper), std::string(unit).c_str(),
                  units::to_controller(j.kind, j.velocity_limit), std::string(unit).c_str(), j.effort_limit,
                  j.kind == JointKind::Prismatic ? "N" : "N m");
    }
    std::printf("links:\n");
    for (const auto& l : m.links) std::printf("  %-12s %7.3f kg\n", l.name.c_str(), l.mass);
    std::printf("moving mass (carriage + arm): %.3f kg\n", m.moving_mass());
    std::printf("total mass: %.3f kg\n", m.total_mass());
    return 0;
  };
}

}  // namespace

std::function<int()> add_model_command(CLI::App& root) { return setup_model(root); }

}  // namespace armbench::app
