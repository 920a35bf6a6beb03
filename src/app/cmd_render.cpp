// `armbench render`: pictures of a recorded case run (stills, frame sequence, MP4, the Case 3
// tool-path figure, or chosen samples), from the time-series CSVs the runner wrote.
//
//   armbench render --case results/case3 --out DIR [--controller sfrbfnc] [--cycle N]
//                   [--frames all|none|T1,T2,...] [--size WxH] [--model models/rvm1_slide.urdf]
//
// Inputs : the case directory (timeseries_<controller>_c<cycle>.csv), the URDF.
// Outputs: PNGs (and motion.mp4) in --out, with a manifest.json ("armbench_output": "render");
//          a one-line summary on stdout. --out follows experiment/output_policy.hpp (a previous
//          rendering is replaced only with --force) and is published with one rename when every
//          picture is written (experiment/staging_dir.hpp): a failure leaves the old one as it was.
// Errors : a missing CSV, a bad size, no GL context, an unwritable --out: RenderError, printed
//          as "armbench: error: ..." with exit status 2.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/command_registry.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/results_format.hpp"
#include "experiment/staging_dir.hpp"
#include "model/robot_model.hpp"
#include "render/case_renderings.hpp"
#include "render/png_writer.hpp"
#include "render/render_error.hpp"

namespace armbench::app {
namespace {

struct RenderArgs {
  std::string case_dir, out_dir, controller = "sfrbfnc", frames = "all", size = "640x480",
                                 model = "models/rvm1_slide.urdf";
  std::optional<int> cycle;
  double fps = 25.0;
  bool reference = false, no_video = false, force = false;
};

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const auto r1 = std::from_chars(text.data(), text.data() + x, w);
    const auto r2 = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    ok = r1.ec == std::errc() && r1.ptr == text.data() + x && r2.ec == std::errc() &&
         r2.ptr == text.data() + text.size() && w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
  }
  if (!ok)
    throw render::RenderError("--size: expected WxH with 16..8192 pixels each (e.g. 640x480), got '" + text + "'");
  return {w, h};
}

std::vector<double> parse_times(const std::string& text) {
  std::vector<double> times;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0.0;
    const auto r = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size() || !(v >= 0.0))
      throw render::RenderError("--frames: expected all, none or a comma-separated list of times in s, got '" + text +
                                "'");
    times.push_back(v);
  }
  if (times.empty()) throw render::RenderError("--frames: empty list of times");
  return times;
}

int render_into(const RenderArgs& a, const std::string& out_dir);

int run_render(const RenderArgs& a) {
  experiment::check_output_target(a.out_dir, experiment::OutputKind::render, a.force, {a.case_dir, a.model});
  experiment::StagingDir staging(a.out_dir);
  const int status = render_into(a, staging.path().string());
  nlohmann::json manifest;
  manifest["tool"] = "armbench";           // the identification of every armbench manifest (manifest.hpp)
  manifest["armbench_output"] = "render";  // which kind, for the --out policy
  manifest["case"] = a.case_dir;
  manifest["controller"] = a.controller;
  manifest["model"] = a.model;
  experiment::write_file_atomically(staging.path() / experiment::kManifestFileName, manifest.dump(2) + "\n");
  staging.commit();
  return status;
}

/// Writes the pictures into `out_dir` (the staging directory); messages name --out.
int render_into(const RenderArgs& a, const std::string& out_dir) {
  render::RenderOptions opt;
  std::tie(opt.width, opt.height) = parse_size(a.size);
  opt.controller = a.controller;
  opt.cycle = a.cycle;
  opt.pose_from_reference = a.reference;
  opt.frame_rate = a.fps;
  opt.video = !a.no_video;
  opt.out_dir = out_dir;
  model::RobotModel robot_model;
  try {
    robot_model = model::load_urdf(a.model);
  } catch (const std::exception& e) {
    throw render::RenderError(std::string("cannot load the robot model (--model): ") + e.what());
  }

  if (a.frames == "all" || a.frames == "none") {
    opt.frames = a.frames == "all";
    const render::CaseRenderingReport rep = render::write_case_renderings(robot_model, a.case_dir, opt);
    std::cout << "render: " << rep.files.size() << " files and " << rep.frame_count << " frames in " << a.out_dir
              << " (video: " << rep.video_status << "; " << rep.renderer << ")\n";
    return 0;
  }
  // Chosen samples: the robot at the recorded sample nearest each requested time.
  const std::vector<double> times = parse_times(a.frames);
  const render::RunTimeseries run =
      render::read_run_timeseries(render::timeseries_path(a.case_dir, a.controller, a.cycle));
  const render::RobotDrawing robot(robot_model);
  render::GlSceneRenderer renderer(opt.surface_factory, opt.width, opt.height, opt.still_supersample);
  for (double t : times) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < run.size(); ++i)
      if (std::abs(run.t[i] - t) < std::abs(run.t[k] - t)) k = i;
    char name[64], caption[160];
    std::snprintf(name, sizeof name, "sample_t%.3f.png", run.t[k]);
    std::snprintf(caption, sizeof caption, "%s  %s  T = %.3f S",
                  std::filesystem::absolute(run.file).parent_path().filename().string().c_str(),
                  run.file.stem().string().c_str(), run.t[k]);
    render::write_png(render::render_run_sample(renderer, robot, run, k, opt, caption),
                      std::filesystem::path(out_dir) / name);
  }
  std::cout << "render: " << times.size() << " samples of " << run.file.string() << " in " << a.out_dir << "\n";
  return 0;
}

std::function<int()> setup(CLI::App& root) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = root.add_subcommand(
      "render", "Render stills, frames and an MP4 of a recorded run (Fig. 10(b) is scripts/plot's)");
  sub->add_option("--case", args->case_dir, "case run directory holding timeseries_<controller>_c<cycle>.csv")
      ->required();
  sub->add_option("--out", args->out_dir,
                  "new directory for the pictures (an existing one only with --force, and only a previous "
                  "rendering)")
      ->required();
  sub->add_flag("--force", args->force, "replace --out when it holds a previous armbench rendering");
  sub->add_option("--controller", args->controller, "controller whose run is shown (flc, sofc, sfrbfnc, pid, hfnc)")
      ->capture_default_str();
  sub->add_option("--cycle", args->cycle, "learning cycle (default: the last recorded one)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--frames", args->frames,
                  "all (stills + frame sequence + MP4), none (stills only) or times in s, e.g. 0,2.5,5")
      ->capture_default_str();
  sub->add_option("--size", args->size, "image size WxH in pixels")->capture_default_str();
  sub->add_option("--model", args->model, "URDF of the robot")->capture_default_str();
  sub->add_option("--fps", args->fps, "frames per simulated second of the frame sequence")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_flag("--reference", args->reference, "pose the robot at the reference instead of the measured joints");
  sub->add_flag("--no-video", args->no_video, "do not encode motion.mp4 even when ffmpeg is installed");
  return [args] { return run_render(*args); };
}

}  // namespace

std::function<int()> add_render_command(CLI::App& root) { return setup(root); }

}  // namespace armbench::app
