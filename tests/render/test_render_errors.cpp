// Bad input to the render layer is a RenderError with a message that says what and where:
// no GL context, an unwritable output path, a run directory without the expected CSV, a
// malformed CSV. Nothing half-written is left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/robot_model.hpp"
#include "render/case_renderings.hpp"
#include "render/png_writer.hpp"
#include "render/render_error.hpp"
#include "render/run_timeseries.hpp"
#include "render/text_overlay.hpp"

namespace armbench::render {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(ARMBENCH_TEST_SCRATCH) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

template <class F>
std::string render_error_message(F&& f) {
  try {
    f();
  } catch (const RenderError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a RenderError";
  return {};
}

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const std::string kHeader =
    "t_s,J1_ref_mm,J1_meas_mm,J1_err_mm,J1_u_V,J1_u_fuzzy_V,J1_u_net_V,J2_ref_deg,J2_meas_deg,J2_err_deg,J2_u_V,"
    "J2_u_fuzzy_V,J2_u_net_V";

TEST(RenderErrors, FailingContextFactoryIsARenderError) {
  const SurfaceFactory no_context = [](int, int) -> std::unique_ptr<RenderSurface> {
    throw RenderError("simulated: OSMesaCreateContextExt failed");
  };
  EXPECT_NE(render_error_message([&] { GlSceneRenderer r(no_context, 64, 64); }).find("OSMesaCreateContextExt"),
            std::string::npos);
  const SurfaceFactory null_surface = [](int, int) { return std::unique_ptr<RenderSurface>(); };
  EXPECT_NE(render_error_message([&] { GlSceneRenderer r(null_surface, 64, 64); }).find("no surface"),
            std::string::npos);
}

TEST(RenderErrors, CaseRenderingsWithoutAContextWriteNothing) {
  const fs::path dir = scratch("no_context");
  write_file(dir / "timeseries_sfrbfnc_c1.csv",
             kHeader + "\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0.005,1,1,0,0,0,0,2,2,0,0,0,0\n");
  RenderOptions opt;
  opt.surface_factory = [](int, int) -> std::unique_ptr<RenderSurface> { throw RenderError("simulated: no GL"); };
  opt.video = false;
  const model::RobotModel m = model::load_urdf(ARMBENCH_TEST_URDF);
  EXPECT_NE(render_error_message([&] { write_case_renderings(m, dir, opt); }).find("simulated: no GL"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "still_start.png"));
  EXPECT_FALSE(fs::exists(dir / "still_end.png"));
}

TEST(RenderErrors, UnwritableOutputPathNamesThePath) {
  const fs::path dir = scratch("unwritable");
  write_file(dir / "a_file", "not a directory");
  const fs::path target = dir / "a_file" / "still.png";  // parent is a regular file
  const std::string msg = render_error_message([&] { write_png(Image(8, 8), target); });
  EXPECT_NE(msg.find(target.string()), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(fs::path(target.string() + ".tmp")));
}

TEST(RenderErrors, CaseRenderingsIntoAnUncreatableDirectory) {
  const fs::path dir = scratch("bad_out");
  write_file(dir / "timeseries_sfrbfnc_c1.csv", kHeader + "\n0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  write_file(dir / "blocker", "x");
  RenderOptions opt;
  opt.out_dir = dir / "blocker" / "pictures";
  const model::RobotModel m = model::load_urdf(ARMBENCH_TEST_URDF);
  EXPECT_NE(render_error_message([&] { write_case_renderings(m, dir, opt); }).find("blocker"), std::string::npos);
}

TEST(RenderErrors, RunDirectoryWithoutTheCsv) {
  const fs::path dir = scratch("no_csv");
  write_file(dir / "timeseries_sofc_c1.csv", kHeader + "\n0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  const std::string msg = render_error_message([&] { timeseries_path(dir, "sfrbfnc", std::nullopt); });
  EXPECT_NE(msg.find("timeseries_sfrbfnc_c<N>.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("timeseries_sofc_c1.csv"), std::string::npos) << msg;  // says what is there
  const std::string cycle_msg = render_error_message([&] { timeseries_path(dir, "sofc", 3); });
  EXPECT_NE(cycle_msg.find("no cycle 3"), std::string::npos) << cycle_msg;
  EXPECT_NE(render_error_message([&] { timeseries_path(dir / "absent", "sofc", std::nullopt); }).find("does not exist"),
            std::string::npos);
}

TEST(RenderErrors, MalformedCsvNamesLineAndColumn) {
  const fs::path dir = scratch("bad_csv");
  write_file(dir / "bad_number.csv", kHeader + "\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0.005,1,abc,0,0,0,0,2,2,0,0,0,0\n");
  const std::string msg = render_error_message([&] { read_run_timeseries(dir / "bad_number.csv"); });
  EXPECT_NE(msg.find(":3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("J1_meas_mm"), std::string::npos) << msg;
  EXPECT_NE(msg.find("abc"), std::string::npos) << msg;

  write_file(dir / "nan.csv", kHeader + "\n0,nan,0,0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_NE(render_error_message([&] { read_run_timeseries(dir / "nan.csv"); }).find("J1_ref_mm"), std::string::npos);
  write_file(dir / "ragged.csv", kHeader + "\n0,0,0\n");
  EXPECT_NE(render_error_message([&] { read_run_timeseries(dir / "ragged.csv"); }).find("3 cells"), std::string::npos);
  write_file(dir / "no_t.csv", "time,J1_ref_mm,J1_meas_mm\n0,0,0\n");
  EXPECT_NE(render_error_message([&] { read_run_timeseries(dir / "no_t.csv"); }).find("'t_s'"), std::string::npos);
  write_file(dir / "empty.csv", kHeader + "\n");
  EXPECT_NE(render_error_message([&] { read_run_timeseries(dir / "empty.csv"); }).find("no data rows"),
            std::string::npos);
}

TEST(RunTimeseries, ReadsColumnsByNameAndMissingJointsAsZero) {
  const fs::path dir = scratch("good_csv");
  // Columns in a different order than usual, J3..J6 absent, tool columns present.
  write_file(
      dir / "timeseries_sfrbfnc_c2.csv",
      "t_s,J2_meas_deg,J2_ref_deg,J1_ref_mm,J1_meas_mm,X_ref_mm,X_meas_mm,Y_ref_mm,Y_meas_mm,Z_ref_mm,Z_meas_mm\n"
      "0,5,6,1,2,300,301,-400,-401,350,351\n0.005,7,8,3,4,302,303,-402,-403,352,353\n");
  write_file(dir / "timeseries_sfrbfnc_c10.csv", "t_s,J1_ref_mm,J1_meas_mm\n0,0,0\n");
  EXPECT_EQ(recorded_cycles(dir, "sfrbfnc"), (std::vector<int>{2, 10}));
  EXPECT_EQ(timeseries_path(dir, "sfrbfnc", std::nullopt).filename(), "timeseries_sfrbfnc_c10.csv");
  const RunTimeseries run = read_run_timeseries(timeseries_path(dir, "sfrbfnc", 2));
  ASSERT_EQ(run.size(), 2u);
  EXPECT_DOUBLE_EQ(run.t[1], 0.005);
  EXPECT_DOUBLE_EQ(run.q_ref[1][0], 3.0);
  EXPECT_DOUBLE_EQ(run.q_meas[1][0], 4.0);
  EXPECT_DOUBLE_EQ(run.q_ref[0][1], 6.0);
  EXPECT_DOUBLE_EQ(run.q_meas[0][1], 5.0);
  EXPECT_DOUBLE_EQ(run.q_meas[0][4], 0.0);
  ASSERT_TRUE(run.has_tool);
  EXPECT_DOUBLE_EQ(run.tool_meas[1][1], -403.0);
}

TEST(FrameSampling, PicksSamplesAtTheFrameRateWithFirstAndLast) {
  std::vector<double> t;
  for (int k = 0; k <= 1000; ++k) t.push_back(k * 0.005);  // 5 s at 200 Hz
  const auto idx = frame_sample_indices(t, 25.0, 1500);
  ASSERT_EQ(idx.size(), 126u);  // 5 s x 25 fps + the first frame
  EXPECT_EQ(idx.front(), 0u);
  EXPECT_EQ(idx[1], 8u);  // 0.04 s
  EXPECT_EQ(idx.back(), 1000u);
  const auto capped = frame_sample_indices(t, 25.0, 11);
  EXPECT_EQ(capped.size(), 11u);
  EXPECT_EQ(capped.back(), 1000u);
}

TEST(Png, RoundTripIsExact) {
  const fs::path dir = scratch("png");
  Image img(33, 17, {10, 20, 30});
  img.fill_rect(3, 4, 20, 9, {250, 1, 128});
  draw_text(img, 1, 1, "J3", 1, {0, 0, 0});
  write_png(img, dir / "a.png");
  const Image back = read_png(dir / "a.png");
  EXPECT_EQ(back.width, 33);
  EXPECT_EQ(back.height, 17);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_NE(img.pixel(3, 1), (Rgb{10, 20, 30}));  // the top stroke of the J
}

TEST(Downsample, AveragesBlocks) {
  Image img(4, 2, {0, 0, 0});
  img.fill_rect(0, 0, 1, 2, {200, 100, 40});  // left column of the first 2x2 block
  const Image half = downsample(img, 2);
  ASSERT_EQ(half.width, 2);
  EXPECT_EQ(half.pixel(0, 0), (Rgb{100, 50, 20}));
  EXPECT_EQ(half.pixel(1, 0), (Rgb{0, 0, 0}));
}

}  // namespace
}  // namespace armbench::render
