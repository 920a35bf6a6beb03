// Bad identification specs are refused before anything runs, naming file, line and field; the
// search space maps bounds and choices as documented.
#include <gtest/gtest.h>

#include <cmath>

#include "common/config_error.hpp"
#include "identify/identify_spec.hpp"
#include "identify/parameter_space.hpp"
#include "identify_fixtures.hpp"

namespace {
using namespace armbench;
using namespace armbench::identify::testing;

// A valid spec on Case 1 (PID, one cycle) with a recorded series written beside it.
struct SpecFixture {
  std::filesystem::path dir;
  std::string text;
  explicit SpecFixture(const std::string& name) : dir(scratch(name)) {
    write_text(dir / "case1.yaml", case_text("case1"));
    std::string csv = "t,J3_meas,J3_err\n";
    for (int k = 0; k <= 10; ++k) csv += std::to_string(k * 0.005) + ",0.5,0.0\n";
    write_text(dir / "rec.csv", csv);
    text =
        "parameters:\n"
        "  - keys: [plant.actuators.J3.motor.rotor_inertia]\n"
        "    bounds: [1.0e-5, 3.0e-5]\n"
        "    scale: log\n"
        "  - keys: [plant.actuators.J3.amplifier.mode]\n"
        "    choices: [voltage, velocity]\n"
        "experiments:\n"
        "  - {name: c1, case: case1.yaml, controller: pid, cycles: 1}\n"
        "targets:\n"
        "  - {kind: timeseries, experiment: c1, file: rec.csv, channels: {J3_meas: 1.0}}\n"
        "  - {kind: metric, experiment: c1, channel: J3, metric: rms_error, value: 0.02}\n";
  }
  identify::IdentifySpec load(const std::string& t, const std::vector<std::string>& sets = {}) const {
    write_text(dir / "spec.yaml", t);
    return identify::load_identify_spec(dir / "spec.yaml", experiment::parse_overrides(sets));
  }
  void expect_error(const std::string& from, const std::string& to, const std::string& field, int line,
                    const std::string& words) const {
    try {
      load(replace_once(text, from, to));
      ADD_FAILURE() << "no error for " << to;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("spec.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(field), std::string::npos) << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
      EXPECT_EQ(e.line(), line) << what;
    }
  }
};

TEST(IdentifySpec, ValidSpecLoadsWithTheStartingModel) {
  const SpecFixture f("spec_valid");
  const auto spec = f.load(f.text);
  ASSERT_EQ(spec.parameters.size(), 2u);
  EXPECT_EQ(spec.parameters[0].start[0], 2.1e-5);
  EXPECT_TRUE(spec.parameters[0].log_scale);
  EXPECT_TRUE(spec.parameters[1].discrete());
  EXPECT_EQ(spec.experiments[0].run.cycles, 1);
  EXPECT_EQ(spec.targets.size(), 2u);
  EXPECT_EQ(spec.targets[0].recorded.t.size(), 11u);
}

TEST(IdentifySpec, BadSpecsNameFileLineAndField) {
  const SpecFixture f("spec_bad");
  f.expect_error("J3.motor.rotor_inertia", "J3.motor.rotor_inertial", "parameters[0].keys[0]", 2, "unknown parameter");
  f.expect_error("[1.0e-5, 3.0e-5]", "[3.0e-5, 1.0e-5]", "parameters[0].bounds", 3, "reversed");
  f.expect_error("[1.0e-5, 3.0e-5]", "[-1.0e-5, 3.0e-5]", "parameters[0].bounds[0]", 3, "physical bounds");
  f.expect_error("[1.0e-5, 3.0e-5]", "[2.5e-5, 3.0e-5]", "parameters[0].bounds", 3, "outside the bounds");
  f.expect_error("choices: [voltage, velocity]", "choices: [voltage, torque]", "parameters[1].choices[1]", 6, "torque");
  f.expect_error("channels: {J3_meas: 1.0}", "channels: {X_err: 1.0}", "targets[0].channels.X_err", 10,
                 "produces no tool channel");
  f.expect_error("channels: {J3_meas: 1.0}", "channels: {J4_meas: 1.0}", "targets[0].channels.J4_meas", 10,
                 "no such column");
  f.expect_error("channel: J3, metric", "channel: Z, metric", "targets[1].channel", 11, "no tool channel");
  f.expect_error("controller: pid", "controller: lqr", "experiments[0].controller", 8, "not a controller");
  f.expect_error("experiment: c1, channel", "experiment: c2, channel", "targets[1].experiment", 11, "no experiment");
  f.expect_error("channel: J3, metric: rms_error,", "channel: J3, cycle: 2, metric: rms_error,", "targets[1].cycle", 11,
                 "runs cycles 1..1");
  const std::string no_targets = f.text.substr(0, f.text.find("targets:")) + "targets: []\n";
  try {
    f.load(no_targets);
    ADD_FAILURE() << "no error for empty targets";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("targets"), std::string::npos) << e.what();
  }
}

TEST(IdentifySpec, SetEditsEveryExperimentAndTheStartingModel) {
  const SpecFixture f("spec_set");
  const auto plain = f.load(f.text);
  const auto spec = f.load(f.text, {"seed=9", "plant.actuators.J3.motor.rotor_inertia=2.5e-5", "plant.friction=false"});
  EXPECT_EQ(spec.experiments[0].config.seed, 9u);
  EXPECT_FALSE(spec.experiments[0].config.plant.friction);
  EXPECT_EQ(spec.start_actuators[2].rotor_inertia, 2.5e-5);
  EXPECT_EQ(spec.parameters[0].start[0], 2.5e-5) << "the fit starts from the overridden model";
  EXPECT_NE(spec.text, plain.text) << "another --set, another checkpoint";
  try {
    f.load(f.text, {"plant.actuators.J3.motor.rotor_inertia=-1"});
    ADD_FAILURE() << "a negative inertia was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "--set") << e.what();
    EXPECT_EQ(e.field(), "plant.actuators.J3.motor.rotor_inertia") << e.what();
    EXPECT_NE(e.problem().find("must be"), std::string::npos) << e.what();
  }
  // A start outside the fitted bounds is the spec's own check, now on the overridden model.
  EXPECT_THROW(f.load(f.text, {"plant.actuators.J3.motor.rotor_inertia=5e-5"}), ConfigError);
}

TEST(IdentifySpec, RecordedSamplesMustLieOnTheControlGrid) {
  SpecFixture f("spec_grid");
  write_text(f.dir / "rec.csv", "t,J3_meas\n0.0,1\n0.0031,1\n");
  f.expect_error("{kind: timeseries", "{kind: timeseries", "targets[0].file", 10, "not a control sample");
}

TEST(ParameterSpace, LogScaleAndCombinations) {
  const SpecFixture f("spec_space");
  const auto spec = f.load(f.text);
  const identify::ParameterSpace space(spec.parameters);
  EXPECT_EQ(space.continuous(), 1u);
  EXPECT_EQ(space.combinations(), 2u);
  EXPECT_NEAR(space.to_value(0, 0.5), std::sqrt(1e-5 * 3e-5), 1e-18);
  EXPECT_NEAR(space.to_unit(0, space.to_value(0, 0.3)), 0.3, 1e-12);
  EXPECT_EQ(space.start_combination(), 0u);  // the committed model is voltage mode
  const auto v = space.values(1, std::vector<double>{1.0});
  EXPECT_EQ(v[0], 3e-5);
  EXPECT_EQ(v[1], 2.0);  // velocity: the third choice of amplifier.mode
  EXPECT_NE(space.combination_label(1).find("velocity"), std::string::npos);
}

}  // namespace

namespace {

TEST(IdentifySpec, CommittedExampleSpecsLoad) {
  using namespace armbench;
  const auto j3 = identify::load_identify_spec(source_dir() / "experiments/identify/j3_drive.yaml");
  EXPECT_EQ(j3.parameters.size(), 4u);
  EXPECT_EQ(j3.targets[0].recorded.t.size(), 901u);
  const auto paper = identify::load_identify_spec(source_dir() / "experiments/identify/paper_sofc.yaml");
  ASSERT_EQ(paper.experiments.size(), 3u);
  EXPECT_EQ(paper.experiments[0].run.cycles, 5);
  EXPECT_EQ(paper.experiments[1].chain_from, 0);  // Case 2 from Case 1's learned state
  EXPECT_EQ(paper.experiments[2].chain_from, 0);
  EXPECT_EQ(paper.targets.size(), 16u);
  EXPECT_EQ(paper.targets[0].cycle, 5);
  EXPECT_EQ(identify::ParameterSpace(paper.parameters).combinations(), 4u);  // J1-J4 mode x J5 mode
}

}  // namespace
