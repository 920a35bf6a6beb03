#include "app/case_pictures.hpp"

#include <iostream>

#include "app/command_registry.hpp"

#ifdef ARMBENCH_HAVE_RENDER
#include "experiment/case_config.hpp"
#include "model/robot_model.hpp"
#include "render/case_renderings.hpp"
#endif

namespace armbench::app {

int render_case_pictures(const std::filesystem::path& case_yaml, const std::filesystem::path& case_dir,
                         const std::string& what, bool progress) {
#ifdef ARMBENCH_HAVE_RENDER
  try {
    const auto model = model::load_urdf(experiment::load_case(case_yaml).urdf.string());
    render::RenderOptions ro;
    ro.controller.clear();  // sfrbfnc when it ran, else the first controller present
    if (progress) {
      const std::string prefix =
          "[" + std::filesystem::absolute(case_dir).lexically_normal().filename().string() + "] render ";
      ro.progress = [prefix](const std::string& line) { std::cerr << prefix << line << std::endl; };
    }
    render::write_case_renderings(model, case_dir, ro);
  } catch (const std::exception& e) {
    std::cerr << "armbench: error: rendering " << what << (what.empty() ? "" : " ")
              << "failed (numbers kept): " << e.what() << "\n";
    return kExitRenderFailed;
  }
#else
  (void)case_yaml;
  (void)case_dir;
  (void)what;
  (void)progress;
#endif
  return 0;
}

}  // namespace armbench::app
