// Case files: the committed cases load, and every kind of bad input is a ConfigError that names
// the file, the line and the field.
#include <gtest/gtest.h>

#include "common/config_error.hpp"
#include "experiment/case_config.hpp"
#include "experiment/controller_yaml.hpp"
#include "experiment/reference.hpp"
#include "model/robot_model.hpp"
#include "test_support.hpp"

namespace armbench::experiment {
namespace {

using testing::case_text;
using testing::replace_once;
using testing::scratch;
using testing::source_dir;
using testing::write_text;

kinematics::JointLimits urdf_limits() {
  return joint_limits_from_model(model::load_urdf((source_dir() / "models/rvm1_slide.urdf").string()));
}

/// Loads `text` (written to a file) and builds its reference; returns the ConfigError thrown.
ConfigError expect_config_error(const std::string& text, const std::string& tag) {
  const auto dir = scratch("case_config_" + tag);
  const auto file = dir / "bad.yaml";
  write_text(file, text);
  try {
    const CaseConfig cfg = load_case(file);
    make_reference(cfg, urdf_limits());
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file.string()) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << tag;
  return ConfigError("", 0, "", "", "");
}

TEST(CaseConfig, CommittedCasesLoadWithPaperDefaults) {
  for (const char* name : {"case1", "case2", "case3"}) {
    const CaseConfig cfg = load_case(source_dir() / "experiments" / (std::string(name) + ".yaml"));
    EXPECT_EQ(cfg.name, name);
    EXPECT_DOUBLE_EQ(cfg.control_rate_hz, 200.0);
    ASSERT_EQ(cfg.controllers.size(), 5u) << "every controller of the core runs in every case";
    const ControllerRun* sofc = cfg.find("sofc");
    ASSERT_NE(sofc, nullptr);
    EXPECT_DOUBLE_EQ(sofc->config.sofc.gamma.at(0), 0.7);
    EXPECT_DOUBLE_EQ(sofc->config.sofc.varsigma.at(0), 0.5);
    EXPECT_DOUBLE_EQ(cfg.find("sfrbfnc")->config.rbfn.initial_width, 20.0);
  }
  const CaseConfig c1 = load_case(source_dir() / "experiments/case1.yaml");
  EXPECT_EQ(c1.find("sofc")->cycles, 5);
  EXPECT_EQ(c1.find("sfrbfnc")->cycles, 2);
  EXPECT_EQ(c1.find("sofc")->total_cycles(), 10);
  EXPECT_EQ(load_case(source_dir() / "experiments/case2.yaml").initial_state_from, "case1");
}

TEST(CaseConfig, ReferencesOfTheCommittedCases) {
  const auto limits = urdf_limits();
  const ReferenceTable r2 = make_reference(load_case(source_dir() / "experiments/case2.yaml"), limits);
  ASSERT_EQ(r2.size(), 1001u);  // 5 s at 200 Hz, both ends included
  EXPECT_TRUE(r2.cartesian);
  // Starts and ends at the paper's points.
  EXPECT_NEAR(r2.tool_mm.front()[0], 300.0, 1e-6);
  EXPECT_NEAR(r2.tool_mm.front()[2], 300.0, 1e-6);
  EXPECT_NEAR(r2.tool_mm.back()[1], -480.0, 1e-6);
  EXPECT_NEAR(r2.tool_mm.back()[2], 570.0, 1e-6);
  // Both the slide and the waist move (shared design).
  EXPECT_GT(std::abs(r2.joints.back()[0] - r2.joints.front()[0]), 100.0);
  EXPECT_GT(std::abs(r2.joints.back()[1] - r2.joints.front()[1]), 30.0);

  const ReferenceTable r3 = make_reference(load_case(source_dir() / "experiments/case3.yaml"), limits);
  ASSERT_EQ(r3.size(), 1701u);  // 4 sides x 2 s + 0.5 s hold
  for (const auto& p : r3.tool_mm) EXPECT_NEAR(p[1], -400.0, 1e-6);
  EXPECT_NEAR(r3.tool_mm[400][0], 400.0, 1e-6);  // second corner at t = 2 s
  EXPECT_NEAR(r3.tool_mm[400][2], 350.0, 1e-6);
  // The FK of the joint references is the tool reference.
  for (std::size_t k = 0; k < r3.size(); k += 97) {
    const CartesianSample p = tool_point_mm(r3.joints[k]);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[a], r3.tool_mm[k][a], 1e-6);
  }

  const ReferenceTable r1 = make_reference(load_case(source_dir() / "experiments/case1.yaml"), limits);
  ASSERT_EQ(r1.size(), 901u);
  // Five points on a sine: centre, +A, centre, -A, centre at t = 0, 1, 2, 3, 4 s.
  EXPECT_NEAR(r1.joints[200][0] - r1.joints[0][0], 40.0, 1e-9);
  EXPECT_NEAR(r1.joints[600][2] - r1.joints[0][2], -15.0, 1e-9);
  EXPECT_NEAR(r1.joints[400][3] - r1.joints[0][3], 0.0, 1e-9);
  EXPECT_NEAR(r1.joints[900][4], r1.joints[0][4], 1e-9);
}

TEST(CaseConfigBadInput, UnknownKey) {
  std::string t = case_text("case2");
  replace_once(t, "control_rate_hz: 200", "control_rate_hz: 200\ncontrol_rate: 100");
  const ConfigError e = expect_config_error(t, "unknown_key");
  EXPECT_EQ(e.field(), "control_rate");
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
}

TEST(CaseConfigBadInput, UnknownControllerParameter) {
  std::string t = case_text("case2");
  replace_once(t, "  sofc: {}", "  sofc: {parameters: {sofc: {gama: 0.7}}}");
  EXPECT_EQ(expect_config_error(t, "unknown_param").field(), "controllers.sofc.parameters.sofc.gama");
}

TEST(CaseConfigBadInput, WrongType) {
  std::string t = case_text("case2");
  replace_once(t, "move_s: 2.5", "move_s: fast");
  const ConfigError e = expect_config_error(t, "wrong_type");
  EXPECT_EQ(e.field(), "trajectory.move_s");
  EXPECT_EQ(e.value(), "fast");
}

TEST(CaseConfigBadInput, MissingFile) {
  std::string t = case_text("case2");
  replace_once(t, "rvm1_slide.urdf", "no_such_robot.urdf");
  const ConfigError e = expect_config_error(t, "missing_file");
  EXPECT_EQ(e.field(), "model.urdf");
  EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
}

TEST(CaseConfigBadInput, MissingCaseFile) { EXPECT_THROW(load_case("/nonexistent/case.yaml"), ConfigError); }

TEST(CaseConfigBadInput, NegativeRate) {
  std::string t = case_text("case2");
  replace_once(t, "control_rate_hz: 200", "control_rate_hz: -200");
  const ConfigError e = expect_config_error(t, "negative_rate");
  EXPECT_EQ(e.field(), "control_rate_hz");
  EXPECT_NE(std::string(e.what()).find("positive"), std::string::npos);
}

TEST(CaseConfigBadInput, PhysicsStepNotDividingControlPeriod) {
  std::string t = case_text("case2");
  replace_once(t, "physics_dt: 0.0005", "physics_dt: 0.0003");
  EXPECT_EQ(expect_config_error(t, "dt").field(), "plant.physics_dt");
}

TEST(CaseConfigBadInput, PlantOptionOutsideItsBounds) {
  std::string t = case_text("case2");
  replace_once(t, "encoder_noise_counts: 0.0", "encoder_noise_counts: -1");
  ConfigError e = expect_config_error(t, "noise");
  EXPECT_EQ(e.field(), "plant.encoder_noise_counts");
  EXPECT_NE(std::string(e.what()).find("must be in [0, 1000] counts"), std::string::npos) << e.what();
  t = case_text("case2");
  replace_once(t, "physics_dt: 0.0005", "physics_dt: 0.02");
  e = expect_config_error(t, "dt_bound");
  EXPECT_EQ(e.field(), "plant.physics_dt");
  EXPECT_NE(std::string(e.what()).find("must be in [1e-05, 0.01] s"), std::string::npos) << e.what();
  t = case_text("case2");
  replace_once(t, "  physics_dt: 0.0005\n", "");
  EXPECT_EQ(expect_config_error(t, "dt_missing").field(), "plant.physics_dt");
}

TEST(CaseConfigBadInput, UnreachableCase2Point) {
  std::string t = case_text("case2");
  replace_once(t, "end_mm: [500, -480, 570]", "end_mm: [500, -1480, 570]");
  const ConfigError e = expect_config_error(t, "unreachable2");
  EXPECT_EQ(e.field(), "trajectory.end_mm");
  EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
}

TEST(CaseConfigBadInput, UnreachableCase3Corner) {
  std::string t = case_text("case3");
  replace_once(t, "[400, -400, 450]", "[400, -400, 1450]");
  const ConfigError e = expect_config_error(t, "unreachable3");
  EXPECT_EQ(e.field(), "trajectory.corners_mm");
  EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
}

TEST(CaseConfigBadInput, Case1TrajectoryOutsideJointLimits) {
  std::string t = case_text("case1");
  // The elbow's range is -100..+10 deg; an amplitude of 60 deg crosses it.
  replace_once(t, "amplitude: [40, 15, 15, 10, 15, 0]", "amplitude: [40, 15, 15, 60, 15, 0]");
  const ConfigError e = expect_config_error(t, "limits1");
  EXPECT_EQ(e.field(), "trajectory.amplitude");
  EXPECT_NE(std::string(e.what()).find("J4"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("joint limits"), std::string::npos) << e.what();
}

TEST(CaseConfigBadInput, Case2StraightLineLeavesTheElbowRange) {
  std::string t = case_text("case2");
  replace_once(t, "interpolation: joint_cubic", "interpolation: straight_line");
  const ConfigError e = expect_config_error(t, "limits2");
  EXPECT_EQ(e.field(), "trajectory");
}

TEST(CaseConfigBadInput, InvalidControllerParameterValue) {
  // A value outside its bounds is reported on load at its own line, with the bound.
  std::string t = case_text("case2");
  replace_once(t, "  sfrbfnc: {}", "  sfrbfnc: {parameters: {rbfn: {initial_width: -20}}}");
  const ConfigError e = expect_config_error(t, "param_value");
  EXPECT_EQ(e.field(), "controllers.sfrbfnc.parameters.rbfn.initial_width");
  EXPECT_EQ(e.value(), "-20");
  EXPECT_NE(std::string(e.what()).find("must be in (0, inf)"), std::string::npos) << e.what();
}

TEST(CaseConfigBadInput, InconsistentControllerParametersNameTheController) {
  // A list of the wrong size is only known once the whole configuration is there: the
  // controller's entry is named, and the parameter in the message.
  std::string t = case_text("case2");
  replace_once(t, "  sofc: {}", "  sofc: {parameters: {sofc: {gamma: [0.7, 0.7]}}}");
  const ConfigError e = expect_config_error(t, "param_size");
  EXPECT_EQ(e.field(), "controllers.sofc");
  EXPECT_NE(std::string(e.what()).find("sofc.gamma: needs 1 or 5 values, has 2"), std::string::npos) << e.what();
}

TEST(CaseConfigBadInput, UnknownController) {
  std::string t = case_text("case2");
  replace_once(t, "  hfnc: {}", "  mpc: {}");
  EXPECT_EQ(expect_config_error(t, "unknown_ctrl").field(), "controllers.mpc");
}

TEST(CaseConfigBadInput, NonFiniteNumber) {
  std::string t = case_text("case2");
  replace_once(t, "hold_s: 2.5", "hold_s: .nan");
  EXPECT_EQ(expect_config_error(t, "nan").field(), "trajectory.hold_s");
}

}  // namespace
}  // namespace armbench::experiment

namespace armbench::experiment {
namespace {

TEST(ControllerYaml, EveryBlockReachesTheConfig) {
  const YamlNode n = YamlNode::parse(
      "paper_joints: 5\n"
      "flc: {beta_error: [1, 2, 3, 4, 5], universe_limit: 2, error_change_per_second: true}\n"
      "sofc: {gamma: 0.3, varsigma: [0.1, 0.2, 0.3, 0.4, 0.5], reward_delay: 2}\n"
      "rbfn: {hidden: 12, input_scale: [1, 100], initial_centre_spread: 10}\n"
      "pid: {kp: 3}\n"
      "hfnc: {use_lm: false, seed: 7}\n"
      "safety: {voltage_max: 5, voltage_min: -5, fault_action: zero}\n",
      "inline.yaml");
  control::ControllerConfig cfg;
  apply_controller_yaml(n, cfg);
  EXPECT_EQ(cfg.flc.beta_error, (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_DOUBLE_EQ(cfg.flc.universe_limit, 2.0);
  EXPECT_TRUE(cfg.flc.error_change_per_second);
  EXPECT_EQ(cfg.sofc.gamma, (std::vector<double>{0.3}));
  EXPECT_EQ(cfg.sofc.varsigma.size(), 5u);
  EXPECT_EQ(cfg.sofc.reward_delay, 2u);
  EXPECT_EQ(cfg.rbfn.hidden, 12u);
  EXPECT_EQ(cfg.rbfn.input_scale, (std::vector<double>{1, 100}));
  EXPECT_EQ(cfg.pid.kp, (std::vector<double>{3}));
  EXPECT_FALSE(cfg.hfnc.use_lm);
  EXPECT_EQ(cfg.hfnc.seed, 7u);
  EXPECT_EQ(cfg.safety.fault_action, control::FaultAction::Zero);
  EXPECT_DOUBLE_EQ(cfg.safety.voltage_max, 5.0);
  // Untouched fields keep the paper defaults.
  EXPECT_DOUBLE_EQ(cfg.rbfn.initial_width, 20.0);
  EXPECT_THROW(apply_controller_yaml(YamlNode::parse("safety: {fault_action: panic}\n", "x.yaml"), cfg), ConfigError);
}

}  // namespace
}  // namespace armbench::experiment

namespace armbench::experiment {
namespace {

TEST(CaseConfig, InitialStateIsResolvedBesideTheOutputDirectory) {
  CaseConfig cfg;
  EXPECT_EQ(resolve_initial_state_dir(cfg, "results/case2"), std::nullopt);
  cfg.initial_state_from = "case1";
  EXPECT_EQ(resolve_initial_state_dir(cfg, "results/case2"), std::filesystem::path("results/case1"));
  EXPECT_EQ(resolve_initial_state_dir(cfg, "results/case2/"), std::filesystem::path("results/case1"));
  cfg.initial_state_from = "/abs/run";
  EXPECT_EQ(resolve_initial_state_dir(cfg, "results/case2"), std::filesystem::path("/abs/run"));
  EXPECT_EQ(learned_state_file("results/case1", "sofc"), std::filesystem::path("results/case1/learned_sofc.txt"));
}

}  // namespace
}  // namespace armbench::experiment
