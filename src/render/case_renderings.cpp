#include "render/case_renderings.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/units.hpp"
#include "render/png_writer.hpp"
#include "render/render_error.hpp"
#include "render/text_overlay.hpp"
#include "render/video_encoder.hpp"

namespace armbench::render {
namespace {

const Eigen::Vector3f kDesiredRgb{0.05f, 0.05f, 0.05f};
const Eigen::Vector3f kActualRgb{0.95f, 0.45f, 0.0f};
constexpr Rgb kCaptionRgb{20, 20, 20};

Eigen::Vector3d mm_to_world(const std::array<double, 3>& p) {
  return {units::m_from_mm(p[0]), units::m_from_mm(p[1]), units::m_from_mm(p[2])};
}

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

int caption_scale(const Image& image) { return std::max(1, image.height / 240); }

/// Text on a white box, so it stays legible over lines and the robot.
void label(Image& image, int x, int y, const std::string& text, int s, Rgb colour) {
  image.fill_rect(x - s, y - s, x + text_width(text, s), y + 8 * s, {255, 255, 255});
  draw_text(image, x, y, text, s, colour);
}

void caption(Image& image, const std::string& text) {
  const int s = caption_scale(image);
  label(image, 4 * s, 4 * s, text, s, kCaptionRgb);
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void say(const RenderOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
  caption(image, caption_text);
  return image;
}

CaseRenderingReport write_case_renderings(const model::RobotModel& model, const std::filesystem::path& case_dir,
                                          const RenderOptions& options) {
  CaseRenderingReport report;
  const std::filesystem::path out_dir = options.out_dir.empty() ? case_dir : options.out_dir;
  std::string controller = options.controller;
  if (controller.empty()) {
    controller = "sfrbfnc";
    for (const char* candidate : {"sfrbfnc", "sofc", "hfnc", "flc", "pid"}) {
      if (!recorded_cycles(case_dir, candidate).empty()) {
        controller = candidate;
        break;
      }
    }
  }
  const std::filesystem::path csv = timeseries_path(case_dir, controller, options.cycle);
  const RunTimeseries run = read_run_timeseries(csv);
  ensure_dir(out_dir);
  const RobotDrawing robot(model);
  const std::string case_name =
      std::filesystem::absolute(case_dir).lexically_normal().filename().string().empty()
          ? std::filesystem::absolute(case_dir).lexically_normal().parent_path().filename().string()
          : std::filesystem::absolute(case_dir).lexically_normal().filename().string();
  std::string cycle_text = csv.stem().string();
  cycle_text = cycle_text.substr(cycle_text.rfind("_c") + 2);
  const std::string label = case_name + "  " + controller + "  CYCLE " + cycle_text;

  auto phase = std::chrono::steady_clock::now();
  if (options.stills) {
    GlSceneRenderer still_renderer(options.surface_factory, options.width, options.height, options.still_supersample);
    report.renderer = still_renderer.renderer_name();
    const std::pair<std::size_t, const char*> stills[] = {{0, "still_start.png"}, {run.size() - 1, "still_end.png"}};
    for (const auto& [k, name] : stills) {
      const Image image =
          render_run_sample(still_renderer, robot, run, k, options, label + "  T = " + format("%.3f", run.t[k]) + " S");
      write_png(image, out_dir / name);
      report.files.push_back(out_dir / name);
    }
    say(options, "stills: 2 PNG, " + format("%.1f", seconds_since(phase)) + " s");
  }

  phase = std::chrono::steady_clock::now();
  if (options.frames) {
    const std::filesystem::path frames_dir = out_dir / "frames";
    ensure_dir(frames_dir);
    clear_frames(frames_dir);
    GlSceneRenderer frame_renderer(options.surface_factory, options.width, options.height, 1);
    report.renderer = frame_renderer.renderer_name();
    const std::vector<std::size_t> samples = frame_sample_indices(run.t, options.frame_rate, options.max_frames);
    char name[32];
    for (std::size_t f = 0; f < samples.size(); ++f) {
      const std::size_t k = samples[f];
      const Image image =
          render_run_sample(frame_renderer, robot, run, k, options, label + "  T = " + format("%.3f", run.t[k]) + " S");
      std::snprintf(name, sizeof name, "frame_%05zu.png", f);
      write_png(image, frames_dir / name, /*fast=*/true);
      if ((f + 1) % std::max<std::size_t>(1, (samples.size() + 3) / 4) == 0 || f + 1 == samples.size())
        say(options, "frames: " + std::to_string(f + 1) + "/" + std::to_string(samples.size()) + " PNG (" +
                         std::to_string((f + 1) * 100 / samples.size()) + " %), " +
                         format("%.1f", seconds_since(phase)) + " s");
    }
    report.frame_count = samples.size();
    if (!options.video) {
      report.video_status = "disabled";
    } else if (!ffmpeg_on_path()) {
      report.video_status = "ffmpeg not on PATH, no video";
    } else {
      // The playback rate that makes the video real time for the frames actually chosen.
      const double duration = run.t.back() - run.t.front();
      const double rate = duration > 0.0 ? static_cast<double>(samples.size() - 1) / duration : options.frame_rate;
      const auto encode_start = std::chrono::steady_clock::now();
      encode_mp4(frames_dir, rate, out_dir / "motion.mp4");
      report.files.push_back(out_dir / "motion.mp4");
      report.video_status = "written";
      say(options, "video: motion.mp4 from " + std::to_string(samples.size()) + " frames at " + format("%.1f", rate) +
                       " frames/s, encoded in " + format("%.1f", seconds_since(encode_start)) + " s");
    }
  } else {
    report.video_status = "no frames requested";
  }
  return report;
}

}  // namespace armbench::render
