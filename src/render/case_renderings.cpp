#include "render/case_renderings.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "render/figure_style.hpp"
#include "render/png_writer.hpp"
#include "render/render_error.hpp"
#include "render/text_overlay.hpp"
#include "render/video_encoder.hpp"

namespace armbench::render {
namespace {

/// Desired and actual tool paths of a run in world metres: from the X/Y/Z columns when the run
/// has them, otherwise from the URDF kinematics of the reference / measured joints.
struct ToolPaths {
  std::vector<Eigen::Vector3d> desired, actual;
};

ToolPaths tool_paths(const RobotDrawing& robot, const RunTimeseries& run) {
  ToolPaths paths;
  paths.desired.reserve(run.size());
  paths.actual.reserve(run.size());
  for (std::size_t k = 0; k < run.size(); ++k) {
    if (run.has_tool) {
      paths.desired.push_back(mm_to_world(run.tool_ref[k]));
      paths.actual.push_back(mm_to_world(run.tool_meas[k]));
    } else {
      paths.desired.push_back(robot.tool_point(robot.link_frames(run.q_ref[k])));
      paths.actual.push_back(robot.tool_point(robot.link_frames(run.q_meas[k])));
    }
  }
  return paths;
}

void ensure_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw RenderError("cannot create output directory " + dir.string() + (ec ? ": " + ec.message() : ""));
}

/// Removes the frame_*.png of an earlier rendering so a shorter run leaves no stale frames.
void clear_frames(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") std::filesystem::remove(entry.path(), ec);
  }
}

// options.controller, or (empty) the first of sfrbfnc, sofc, hfnc, flc, pid the directory holds.
std::string shown_controller(const std::filesystem::path& case_dir, const RenderOptions& options) {
  if (!options.controller.empty()) return options.controller;
  for (const char* candidate : {"sfrbfnc", "sofc", "hfnc", "flc", "pid"})
    if (!recorded_cycles(case_dir, candidate).empty()) return candidate;
  return "sfrbfnc";
}

// The case directory's own name ("case3"), also for a path that ends in a separator.
std::string case_name_of(const std::filesystem::path& case_dir) {
  const std::filesystem::path dir = std::filesystem::absolute(case_dir).lexically_normal();
  return dir.filename().string().empty() ? dir.parent_path().filename().string() : dir.filename().string();
}

// The caption's "<case>  <controller>  CYCLE <n>", the cycle read from the CSV's name.
std::string run_label(const std::string& case_name, const std::string& controller, const std::filesystem::path& csv) {
  std::string cycle_text = csv.stem().string();
  cycle_text = cycle_text.substr(cycle_text.rfind("_c") + 2);
  return case_name + "  " + controller + "  CYCLE " + cycle_text;
}

std::string sample_caption(const std::string& label, const RunTimeseries& run, std::size_t k) {
  return label + "  T = " + format_number("%.3f", run.t[k]) + " S";
}

void say(const RenderOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What the stills and frames are drawn from.
struct ShownRun {
  const RobotDrawing& robot;
  const RunTimeseries& run;
  std::string label;
};

void write_stills(const ShownRun& shown, const RenderOptions& options, const std::filesystem::path& out_dir,
                  CaseRenderingReport& report) {
  const auto start = std::chrono::steady_clock::now();
  GlSceneRenderer renderer(options.surface_factory, options.width, options.height, options.still_supersample);
  report.renderer = renderer.renderer_name();
  const std::pair<std::size_t, const char*> stills[] = {{0, "still_start.png"},
                                                        {shown.run.size() - 1, "still_end.png"}};
  for (const auto& [k, name] : stills) {
    const Image image =
        render_run_sample(renderer, shown.robot, shown.run, k, options, sample_caption(shown.label, shown.run, k));
    write_png(image, out_dir / name);
    report.files.push_back(out_dir / name);
  }
  say(options, "stills: 2 PNG, " + format_number("%.1f", seconds_since(start)) + " s");
}

// motion.mp4 from the frames, when asked for and ffmpeg is on PATH; the playback rate makes the
// video real time for the frames actually chosen.
void encode_video(const RunTimeseries& run, std::size_t frames, const RenderOptions& options,
                  const std::filesystem::path& out_dir, CaseRenderingReport& report) {
  if (!options.video) {
    report.video_status = "disabled";
    return;
  }
  if (!ffmpeg_on_path()) {
    report.video_status = "ffmpeg not on PATH, no video";
    return;
  }
  const double duration = run.t.back() - run.t.front();
  const double rate = duration > 0.0 ? static_cast<double>(frames - 1) / duration : options.frame_rate;
  const auto start = std::chrono::steady_clock::now();
  encode_mp4(out_dir / "frames", rate, out_dir / "motion.mp4");
  report.files.push_back(out_dir / "motion.mp4");
  report.video_status = "written";
  say(options, "video: motion.mp4 from " + std::to_string(frames) + " frames at " + format_number("%.1f", rate) +
                   " frames/s, encoded in " + format_number("%.1f", seconds_since(start)) + " s");
}

void write_frames(const ShownRun& shown, const RenderOptions& options, const std::filesystem::path& out_dir,
                  CaseRenderingReport& report) {
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path frames_dir = out_dir / "frames";
  ensure_dir(frames_dir);
  clear_frames(frames_dir);
  GlSceneRenderer renderer(options.surface_factory, options.width, options.height, 1);
  report.renderer = renderer.renderer_name();
  const std::vector<std::size_t> samples = frame_sample_indices(shown.run.t, options.frame_rate, options.max_frames);
  char name[32];
  for (std::size_t f = 0; f < samples.size(); ++f) {
    const std::size_t k = samples[f];
    const Image image =
        render_run_sample(renderer, shown.robot, shown.run, k, options, sample_caption(shown.label, shown.run, k));
    std::snprintf(name, sizeof name, "frame_%05zu.png", f);
    write_png(image, frames_dir / name, /*fast=*/true);
    if ((f + 1) % std::max<std::size_t>(1, (samples.size() + 3) / 4) == 0 || f + 1 == samples.size())
      say(options, "frames: " + std::to_string(f + 1) + "/" + std::to_string(samples.size()) + " PNG (" +
                       std::to_string((f + 1) * 100 / samples.size()) + " %), " +
                       format_number("%.1f", seconds_since(start)) + " s");
  }
  report.frame_count = samples.size();
  encode_video(shown.run, samples.size(), options, out_dir, report);
}

}  // namespace

std::vector<std::size_t> frame_sample_indices(const std::vector<double>& t, double frame_rate, std::size_t max_frames) {
  if (t.empty()) return {};
  if (!(frame_rate > 0.0)) throw RenderError("frame rate must be positive, got " + std::to_string(frame_rate));
  if (max_frames < 2) max_frames = 2;
  const double t0 = t.front(), duration = t.back() - t.front();
  double rate = frame_rate;
  if (duration * rate + 1.0 > static_cast<double>(max_frames))
    rate = (static_cast<double>(max_frames) - 1.0) / duration;
  std::vector<std::size_t> out;
  const std::size_t n = duration > 0.0 ? static_cast<std::size_t>(std::floor(duration * rate + 1e-9)) + 1 : 1;
  std::size_t k = 0;
  for (std::size_t f = 0; f < n; ++f) {
    const double tf = t0 + static_cast<double>(f) / rate;
    while (k + 1 < t.size() && std::abs(t[k + 1] - tf) <= std::abs(t[k] - tf)) ++k;
    if (out.empty() || out.back() != k) out.push_back(k);
  }
  if (out.back() != t.size() - 1) out.push_back(t.size() - 1);
  return out;
}

Image render_run_sample(GlSceneRenderer& renderer, const RobotDrawing& robot, const RunTimeseries& run, std::size_t k,
                        const RenderOptions& options, const std::string& caption_text) {
  if (k >= run.size()) throw RenderError("sample " + std::to_string(k) + " is past the end of " + run.file.string());
  Scene scene;
  scene.floor.z = -0.05;  // the rail's underside in models/rvm1_slide.urdf (base_link box, 50 mm)
  robot.append_to(scene, robot.link_frames(options.pose_from_reference ? run.q_ref[k] : run.q_meas[k]));
  const ToolPaths paths = tool_paths(robot, run);
  Polyline desired{paths.desired, kDesiredRgb, 1.5f, false, false};
  Polyline actual{
      {paths.actual.begin(), paths.actual.begin() + static_cast<std::ptrdiff_t>(k) + 1}, kActualRgb, 2.5f, false, true};
  scene.lines.push_back(std::move(desired));
  scene.lines.push_back(std::move(actual));
  Image image = renderer.render(scene, options.camera);
  draw_caption(image, caption_text, kCaptionRgb);
  return image;
}

CaseRenderingReport write_case_renderings(const model::RobotModel& model, const std::filesystem::path& case_dir,
                                          const RenderOptions& options) {
  CaseRenderingReport report;
  const std::filesystem::path out_dir = options.out_dir.empty() ? case_dir : options.out_dir;
  const std::string controller = shown_controller(case_dir, options);
  const std::filesystem::path csv = timeseries_path(case_dir, controller, options.cycle);
  const RunTimeseries run = read_run_timeseries(csv);
  ensure_dir(out_dir);
  const RobotDrawing robot(model);
  const std::string case_name = case_name_of(case_dir);
  const ShownRun shown{robot, run, run_label(case_name, controller, csv)};

  if (options.stills) write_stills(shown, options, out_dir, report);
  if (options.frames) {
    write_frames(shown, options, out_dir, report);
  } else {
    report.video_status = "no frames requested";
  }
  return report;
}

}  // namespace armbench::render
