// Sweeps (src/sweep): the classification on constructed signals, reproducible truncated draws,
// the point numbering, and bad sweep files refused before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "common/config_error.hpp"
#include "sweep/classification.hpp"
#include "sweep/sampling.hpp"
#include "sweep/sweep_point.hpp"
#include "sweep/sweep_spec.hpp"

namespace armbench::sweep {
namespace {

namespace fs = std::filesystem;
fs::path source_dir() { return ARMBENCH_SOURCE_DIR; }
fs::path tiny() { return source_dir() / "tests/sweep/data/tiny.yaml"; }

// A 4.5 s cycle at 200 Hz: a sine reference of amplitude 10 and period 4 s, the response lagging 20 ms.
struct Signals {
  std::vector<double> r, y, u;
  double t = 4.5;
};
Signals smooth() {
  Signals s;
  for (int k = 0; k <= 900; ++k) {
    const double t = k / 200.0;
    s.r.push_back(10.0 * std::sin(2 * std::numbers::pi * t / 4.0));
    s.y.push_back(10.0 * std::sin(2 * std::numbers::pi * (t - 0.02) / 4.0));
    s.u.push_back(3.0 * std::cos(2 * std::numbers::pi * t / 4.0));
  }
  return s;
}
Classification classify(const Signals& s) { return classify_channel(s.r, s.y, s.u, s.t); }

TEST(Classification, ASmoothLaggingResponseTracks) {
  const Classification c = classify(smooth());
  EXPECT_EQ(c.behaviour, Behaviour::Tracks);
  EXPECT_LT(c.error_swing_hz, 1.0);
  EXPECT_LT(c.command_swing_hz, 1.0);
}

TEST(Classification, AnErrorLimitCycleOscillates) {
  Signals s = smooth();
  for (std::size_t k = 0; k < s.y.size(); ++k) s.y[k] += 1.0 * std::sin(2 * std::numbers::pi * 8.0 * k / 200.0);
  const Classification c = classify(s);
  EXPECT_EQ(c.behaviour, Behaviour::Oscillates);
  EXPECT_NEAR(c.error_swing_hz, 8.0, 1.0);
}

TEST(Classification, AChatteringCommandOscillates) {
  Signals s = smooth();
  for (std::size_t k = 0; k < s.u.size(); ++k) s.u[k] += (k / 5) % 2 ? 1.0 : -1.0;  // 20 Hz, +-1 V
  const Classification c = classify(s);
  EXPECT_EQ(c.behaviour, Behaviour::Oscillates);
  EXPECT_NEAR(c.command_swing_hz, 20.0, 1.0);
  EXPECT_LT(c.error_swing_hz, 1.0) << "the error alone would track";
}

TEST(Classification, AResponseThatRunsAwayIsUnstable) {
  Signals s = smooth();
  for (std::size_t k = 0; k < s.y.size(); ++k) s.y[k] += 0.1 * std::exp(k / 150.0);  // e^6 = 40 > 20
  EXPECT_EQ(classify(s).behaviour, Behaviour::Unstable);
  s = smooth();
  s.u[100] = std::nan("");
  EXPECT_EQ(classify(s).behaviour, Behaviour::Unstable);
}

TEST(Classification, AJointHeldStillIsJudgedOnOneUnit) {
  const std::vector<double> r(901, 0.0), quiet(901, 0.3), strayed(901, 1.5);
  EXPECT_EQ(classify_channel(r, quiet, {}, 4.5).behaviour, Behaviour::Tracks);
  EXPECT_EQ(classify_channel(r, strayed, {}, 4.5).behaviour, Behaviour::Unstable);
}

TEST(Sampling, DrawsAreReproducibleIndependentAndTruncated) {
  SampledParameter p;
  p.distribution = Distribution::Normal;
  p.a = 0.0;
  p.b = 1.0;
  params::Spec positive;
  positive.physical = params::positive();
  double sum = 0.0;
  for (std::size_t s = 0; s < 2000; ++s) {
    const std::optional<double> v = draw(p, 7, s, 0, positive, params::Type::Real);
    ASSERT_TRUE(v);
    EXPECT_GT(*v, 0.0) << "truncated to (0, inf)";
    EXPECT_EQ(v, draw(p, 7, s, 0, positive, params::Type::Real)) << "the same draw whatever came before";
    sum += *v;
  }
  EXPECT_NEAR(sum / 2000.0, std::sqrt(2.0 / std::numbers::pi), 0.05) << "the half-normal's mean";
  EXPECT_NE(draw(p, 7, 0, 0, positive, params::Type::Real), draw(p, 8, 0, 0, positive, params::Type::Real));
  params::Spec far;
  far.physical = params::closed(100.0, 101.0);
  EXPECT_FALSE(draw(p, 7, 0, 0, far, params::Type::Real)) << "a distribution that misses the bounds";
}

TEST(SweepSpec, PointsAreGridThenSamplesThenSeeds) {
  const SweepSpec spec = load_sweep(tiny());
  ASSERT_EQ(point_count(spec), 8u);
  EXPECT_EQ(axis_columns(spec), (std::vector<std::string>{"parameters.sofc.gamma", "kt_J2_J3", "seed"}));
  const SweepPoint p5 = make_point(spec, 5);  // gamma 3, sample 0, seed 2
  EXPECT_EQ(p5.values[0], "3");
  EXPECT_EQ(p5.values[2], "2");
  EXPECT_EQ(p5.overrides.front(), (experiment::Override{"parameters.sofc.gamma", "3"}));
  EXPECT_EQ(make_point(spec, 1).values[1], make_point(spec, 5).values[1]) << "the same plants on every grid point";
  EXPECT_NE(make_point(spec, 1).values[1], make_point(spec, 3).values[1]);
  EXPECT_EQ(p5.overrides.size(), 4u) << "gamma, two kt keys of one draw, the seed";
}

TEST(SweepSpec, PreparedPointsCarryEveryOverride) {
  const PreparedSweep s = prepare_sweep(tiny());
  ASSERT_EQ(s.points.size(), 8u);
  const PreparedCase& c = s.points[5].cases.at(0);
  EXPECT_EQ(c.cfg.seed, 2u);
  EXPECT_EQ(c.cfg.find("sofc")->config.sofc.gamma, std::vector<double>{3.0});
  EXPECT_DOUBLE_EQ(c.actuators[1].kt, c.actuators[2].kt) << "one draw for both keys";
  EXPECT_EQ(c.runs.size(), 2u);
  EXPECT_EQ(c.ref, s.points[0].cases[0].ref) << "no point changes the reference: it is shared";
}

// A sweep file derived from tiny.yaml with one line replaced (written to the working directory, so
// the source tree is never touched); the ConfigError it is refused with.
std::string refusal(const std::string& from, const std::string& to) {
  std::ifstream in(tiny());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  if (at == std::string::npos) return "fixture: '" + from + "' not in tiny.yaml";
  text.replace(at, from.size(), to);
  for (auto rel = text.find("../../../experiments/"); rel != std::string::npos;
       rel = text.find("../../../experiments/"))
    text.replace(rel, 21, (source_dir() / "experiments").string() + "/");  // the copy lives in the build tree
  const fs::path file = fs::current_path() / ("bad_" + std::to_string(std::hash<std::string>{}(to)) + ".yaml");
  std::ofstream(file) << text;
  try {
    prepare_sweep(file);
  } catch (const ConfigError& e) {
    fs::remove(file);
    return e.what();
  }
  fs::remove(file);
  return "(accepted)";
}

TEST(SweepSpec, BadSweepFilesAreRefusedBeforeAnythingRuns) {
  const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases = {
      {{"seeds: [1, 2]", "seeds: [1, 2]\nsteps: 3"}, "unknown key"},
      {{"values: [0.3, 3]", "values: []"}, "an axis needs at least one value"},
      {{"values: [0.3, 3]", "values: [0.3, -3]"}, "must be in"},
      {{"values: [0.3, 3]", "range: {from: 0, to: 3, count: 4, scale: log}"}, "a log range needs from > 0"},
      {{"  seed: 11\n", ""}, "need a seed"},
      {{"controllers: [pid, sofc]", "controllers: [pid, sofc, nosuch]"}, "not a controller of"},
      {{"key: parameters.sofc.gamma", "key: parameters.sofc.gama"}, "unknown key"},
      {{"distribution: uniform", "distribution: cauchy"}, "expected uniform, normal or lognormal"},
      {{"plant.actuators.J2.motor.kt, plant", "trajectory.period_s, plant"}, "not a numeric schema parameter"},
      {{"case: ../../../experiments/case1.yaml", "case: ../../../experiments/case2.yaml"}, "no earlier case"},
  };
  for (const auto& [edit, fragment] : cases) {
    const std::string what = refusal(edit.first, edit.second);
    EXPECT_NE(what.find(fragment), std::string::npos) << edit.second << " -> " << what;
    EXPECT_NE(what.find("bad_"), std::string::npos) << "names the sweep file: " << what;
  }
}

}  // namespace
}  // namespace armbench::sweep
