#include "app/case_pictures.hpp"

#include <iostream>
#include <system_error>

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
  const std::filesystem::path pictures_dir = case_dir / ".pictures.partial";
  try {
    const auto model = model::load_urdf(experiment::load_case(case_yaml).urdf.string());
    render::RenderOptions ro;
    ro.controller.clear();  // sfrbfnc when it ran, else the first controller present
    if (progress) {
      const std::string prefix =
          "[" + std::filesystem::absolute(case_dir).lexically_normal().filename().string() + "] render ";
      ro.progress = [prefix](const std::string& line) { std::cerr << prefix << line << std::endl; };
    }
    // Into a subdirectory first, moved beside the numbers only when every picture is written: a
    // failure (a full disk, no GL context) leaves the numbers and no partial set of pictures.
    ro.out_dir = pictures_dir;
    std::filesystem::create_directories(pictures_dir);
    render::write_case_renderings(model, case_dir, ro);
    for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(pictures_dir))
      std::filesystem::rename(e.path(), case_dir / e.path().filename());
    std::filesystem::remove(pictures_dir);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove_all(pictures_dir, ec);
    std::cerr << "armbench: error: rendering " << what << (what.empty() ? "" : " ")
              << "failed (numbers kept, no pictures): " << e.what() << "\n";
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
