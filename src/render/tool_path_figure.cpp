#include "render/tool_path_figure.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "common/units.hpp"
#include "render/figure_style.hpp"
#include "render/png_writer.hpp"
#include "render/render_error.hpp"
#include "render/text_overlay.hpp"

namespace armbench::render {
namespace {

// One compared controller's run (its last recorded cycle).
struct ComparedRun {
  std::string controller;
  int cycle;
  RunTimeseries run;
};

// The plane of the desired path and how the figure looks at it.
struct PlaneView {
  Eigen::Vector3d centre, normal, up, right;
  double half_extent = 0.0;  ///< m, the desired path's half width or height in the plane
};

const Eigen::Vector3f kPathColours[] = {{0.85f, 0.10f, 0.10f},
                                        {0.10f, 0.30f, 0.90f},
                                        {0.10f, 0.60f, 0.20f},
                                        {0.60f, 0.20f, 0.70f},
                                        {0.50f, 0.40f, 0.10f}};
constexpr std::size_t kNumPathColours = 5;

std::vector<ComparedRun> read_compared_runs(const std::filesystem::path& case_dir, const RenderOptions& options) {
  std::vector<ComparedRun> runs;
  for (const std::string& c : options.path_controllers) {
    const auto cycles = recorded_cycles(case_dir, c);
    if (cycles.empty()) continue;
    RunTimeseries run = read_run_timeseries(timeseries_path(case_dir, c, std::nullopt));
    if (!run.has_tool) throw RenderError(run.file.string() + ": no X/Y/Z tool columns, cannot draw the tool paths");
    runs.push_back({c, cycles.back(), std::move(run)});
  }
  if (runs.empty())
    throw RenderError("run directory " + case_dir.string() + " has no time series of any of the compared controllers");
  return runs;
}

// The plane of the desired path (least-squares normal) and the view square-on to it, from the
// side away from the robot's base.
PlaneView plane_of(const std::vector<Eigen::Vector3d>& desired) {
  PlaneView v;
  v.centre = Eigen::Vector3d::Zero();
  for (const auto& p : desired) v.centre += p;
  v.centre /= static_cast<double>(desired.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : desired) cov += (p - v.centre) * (p - v.centre).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  v.normal = eig.eigenvectors().col(0);
  const Eigen::Vector3d base(0.3, 0.0, 0.3);  // the robot's waist at q1 = 0 (shared geometry)
  if (v.normal.dot(v.centre - base) < 0) v.normal = -v.normal;
  v.up = Eigen::Vector3d::UnitZ() - v.normal.dot(Eigen::Vector3d::UnitZ()) * v.normal;
  if (v.up.norm() < 0.3) v.up = Eigen::Vector3d::UnitX() - v.normal.dot(Eigen::Vector3d::UnitX()) * v.normal;
  v.up.normalize();
  v.right = v.up.cross(v.normal);  // screen right when looking along -normal
  for (const auto& p : desired)
    v.half_extent =
        std::max({v.half_extent, std::abs((p - v.centre).dot(v.up)), std::abs((p - v.centre).dot(v.right))});
  v.half_extent = std::max(v.half_extent, 0.01);
  return v;
}

double view_half_size(const PlaneView& v) { return v.half_extent * 1.75; }  // room for the deviation and labels

Camera square_on_camera(const PlaneView& v) {
  Camera cam;
  cam.fov_y_deg = 20.0;
  const double distance = view_half_size(v) / std::tan(cam.fov_y_deg * 3.14159265358979323846 / 360.0);
  cam.target = v.centre;
  cam.eye = v.centre + v.normal * distance;
  cam.up = v.up;
  cam.near_m = distance * 0.5;
  cam.far_m = distance * 2.0;
  return cam;
}

// A 10 mm grid in the plane gives the scale of the magnified deviation (every fifth line darker).
void add_grid(const PlaneView& v, Scene& scene) {
  const double grid = 0.010;
  const int n = static_cast<int>(std::ceil(view_half_size(v) * 1.4 / grid));
  for (int i = -n; i <= n; ++i) {
    const Eigen::Vector3d a = v.centre + v.right * (i * grid) - v.up * (n * grid),
                          b = v.centre + v.right * (i * grid) + v.up * (n * grid);
    const Eigen::Vector3d c = v.centre + v.up * (i * grid) - v.right * (n * grid),
                          d = v.centre + v.up * (i * grid) + v.right * (n * grid);
    const Eigen::Vector3f grey =
        (i % 5 == 0) ? Eigen::Vector3f(0.78f, 0.78f, 0.80f) : Eigen::Vector3f(0.90f, 0.90f, 0.92f);
    scene.lines.push_back({{a, b}, grey, 1.0f, false});
    scene.lines.push_back({{c, d}, grey, 1.0f, false});
  }
}

// Each run's actual path, its deviation magnified m times; returns the legend lines.
std::vector<std::string> add_actual_paths(const std::vector<ComparedRun>& runs, double m, Scene& scene) {
  std::vector<std::string> legend;
  for (std::size_t e = 0; e < runs.size(); ++e) {
    const RunTimeseries& run = runs[e].run;
    std::vector<Eigen::Vector3d> shown;
    double max_dev_mm = 0.0;
    for (std::size_t k = 0; k < run.size(); ++k) {
      const Eigen::Vector3d r = mm_to_world(run.tool_ref[k]), a = mm_to_world(run.tool_meas[k]);
      shown.push_back(r + m * (a - r));
      max_dev_mm = std::max(max_dev_mm, units::mm_from_m((a - r).norm()));
    }
    scene.lines.push_back({std::move(shown), kPathColours[e % kNumPathColours], 2.0f, true});
    std::string name = runs[e].controller;
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
    legend.push_back(name + " (CYCLE " + std::to_string(runs[e].cycle) + "): MAX DEVIATION " +
                     format_number("%.4f", max_dev_mm) + " MM");
  }
  return legend;
}

// The title lines at the top, the legend (colour swatch + text) at the bottom.
void draw_titles_and_legend(Image& image, double m, const std::vector<std::string>& legend) {
  const int s = caption_scale(image);
  const int line_h = 9 * s;
  int y = 4 * s;
  draw_label(image, 4 * s, y, "DESIRED PATH (BLACK) AND ACTUAL TOOL PATHS", s, kCaptionRgb);
  y += line_h;
  draw_label(image, 4 * s, y, "DEVIATION MAGNIFIED " + format_number("%g", m) + "X, GRID 10 MM", s, kCaptionRgb);
  for (std::size_t e = 0; e < legend.size(); ++e) {
    const Eigen::Vector3f c = kPathColours[e % kNumPathColours];
    const Rgb rgb{static_cast<std::uint8_t>(c.x() * 255), static_cast<std::uint8_t>(c.y() * 255),
                  static_cast<std::uint8_t>(c.z() * 255)};
    const int ly = image.height - static_cast<int>(legend.size() - e) * line_h - 2 * s;
    image.fill_rect(3 * s, ly - s, 15 * s, ly + 8 * s, {255, 255, 255});
    image.fill_rect(4 * s, ly + 2 * s, 12 * s, ly + 5 * s, rgb);
    draw_label(image, 15 * s, ly, legend[e], s, rgb);
  }
}

}  // namespace

std::filesystem::path write_tool_path_figure(const std::filesystem::path& case_dir, const RenderOptions& options,
                                             const std::filesystem::path& out_dir) {
  const std::vector<ComparedRun> runs = read_compared_runs(case_dir, options);
  const double m = options.deviation_magnification;
  if (!(m > 0.0) || !std::isfinite(m))
    throw RenderError("deviation magnification must be positive, got " + std::to_string(m));
  std::vector<Eigen::Vector3d> desired;
  for (const auto& p : runs.front().run.tool_ref) desired.push_back(mm_to_world(p));
  const PlaneView view = plane_of(desired);

  Scene scene;
  scene.floor.enabled = false;
  add_grid(view, scene);
  scene.lines.push_back({desired, kDesiredRgb, 2.0f, true});
  const std::vector<std::string> legend = add_actual_paths(runs, m, scene);

  GlSceneRenderer renderer(options.surface_factory, options.width, options.height, options.still_supersample);
  Image image = renderer.render(scene, square_on_camera(view));
  draw_titles_and_legend(image, m, legend);
  const std::filesystem::path file = out_dir / "square_paths.png";
  write_png(image, file);
  return file;
}

}  // namespace armbench::render
