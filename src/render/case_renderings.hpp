#pragma once
// The pictures of one recorded case run, called by `armbench run` / `reproduce` after the CSVs
// are written and by `armbench render`.
//
// Inputs : the RobotModel (visual geometry), a case directory holding
//          timeseries_<controller>_c<cycle>.csv files (shared-design columns), RenderOptions.
// Outputs (in options.out_dir, default the case directory):
//   still_start.png, still_end.png  robot at the first / last sample, desired (black) and actual
//                                   (orange) tool paths, a caption naming case, controller, cycle
//   frames/frame_%05d.png           the motion at options.frame_rate frames per simulated second
//   motion.mp4                      from the frames when ffmpeg is on PATH (H.264, yuv420p)
//   (Fig. 10(b), the tool paths on the Case 3 square, is a plot of scripts/plot: a figure to be read
//   as a plot has axes, ticks and a legend, not text burnt into a rendering.)
// Errors : every failure is a RenderError (distinct type, so a caller can report it and keep
//          the rest of a reproduction); PNGs are written atomically (tmp + rename).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.hpp"
#include "render/camera.hpp"
#include "render/gl_scene_renderer.hpp"
#include "render/osmesa_surface.hpp"
#include "render/robot_drawing.hpp"
#include "render/run_timeseries.hpp"

namespace armbench::render {

struct RenderOptions {
  int width = 640;
  int height = 480;
  int still_supersample = 2;  ///< anti-aliasing of the stills (frames use 1)
  /// Whose run the stills and frames show; empty: the first of sfrbfnc, sofc, hfnc, flc, pid
  /// that the directory holds (so a run of any subset of controllers gets its pictures).
  std::string controller = "sfrbfnc";
  std::optional<int> cycle;          ///< nullopt: the last recorded cycle
  bool pose_from_reference = false;  ///< draw J<i>_ref instead of the measured J<i>_meas
  bool stills = true;
  bool frames = true;
  bool video = true;              ///< only when frames are written and ffmpeg is on PATH
  double frame_rate = 25.0;       ///< frames per simulated second
  std::size_t max_frames = 1500;  ///< the frame rate is lowered for longer runs
  Camera camera = default_robot_camera();
  SurfaceFactory surface_factory = osmesa_surface_factory();
  std::filesystem::path out_dir;  ///< empty: the case directory
  /// Called with one progress line per phase (stills, every quarter of the frames, the video),
  /// each with its units ("frames: 100/201 (50 %), 2.1 s"); empty: silent.
  std::function<void(const std::string&)> progress;
};

struct CaseRenderingReport {
  std::vector<std::filesystem::path> files;  ///< every PNG / MP4 written (frames counted, not listed)
  std::size_t frame_count = 0;
  std::string video_status;  ///< "written", "ffmpeg not on PATH", "disabled", ...
  std::string renderer;      ///< GL_RENDERER of the surface used
};

CaseRenderingReport write_case_renderings(const model::RobotModel& model, const std::filesystem::path& case_dir,
                                          const RenderOptions& options);

/// Indices of the samples shown at `frame_rate` frames per simulated second (at most
/// max_frames, the first and the last sample always included).
std::vector<std::size_t> frame_sample_indices(const std::vector<double>& t, double frame_rate, std::size_t max_frames);

/// The robot at sample k of a run with both tool paths (up to k for the actual one), captioned.
Image render_run_sample(GlSceneRenderer& renderer, const RobotDrawing& robot, const RunTimeseries& run, std::size_t k,
                        const RenderOptions& options, const std::string& caption);

}  // namespace armbench::render
