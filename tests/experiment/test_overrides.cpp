// --set KEY=VALUE overrides (experiment/overrides.hpp): each kind of key lands where the file would
// hold it, and a bad override is refused with the file loader's own problem, naming the override.
#include <gtest/gtest.h>

#include "common/config_error.hpp"
#include "control/controller_schema.hpp"
#include "experiment/case_config.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/overrides.hpp"
#include "test_support.hpp"

namespace armbench::experiment {
namespace {

using testing::case_text;
using testing::replace_once;
using testing::scratch;
using testing::source_dir;
using testing::write_text;

std::filesystem::path case1() { return source_dir() / "experiments/case1.yaml"; }

CaseConfig with(const std::vector<std::string>& sets) { return load_case(case1(), parse_overrides(sets)); }

ConfigError refused(const std::vector<std::string>& sets) {
  try {
    const CaseConfig cfg = with(sets);
    load_case_actuators(cfg);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for --set " << sets.front();
  return ConfigError("", 0, "", "", "");
}

// The problem the loader reports for the same edit made in the file itself.
std::string file_problem(const std::string& from, const std::string& to, const std::string& tag) {
  std::string text = case_text("case1");
  replace_once(text, from, to);
  const auto file = scratch("overrides_" + tag) / "case.yaml";
  write_text(file, text);
  try {
    load_case(file);
  } catch (const ConfigError& e) {
    return e.problem();
  }
  return "(the file was accepted)";
}

TEST(Overrides, ParseSplitsAtTheFirstEqualsSign) {
  EXPECT_EQ(parse_override("a.b=c=d"), (Override{"a.b", "c=d"}));
  EXPECT_EQ(override_text(parse_override("seed=3")), "seed=3");
  for (const char* bad : {"seed", "=3", "seed=", "a b=1"}) EXPECT_THROW(parse_override(bad), UsageError) << bad;
}

TEST(Overrides, ControllerKeyLongAndShortFormsAreTheSame) {
  const CaseConfig a = with({"controllers.sofc.gamma=3"});
  const CaseConfig b = with({"controllers.sofc.parameters.sofc.gamma=3"});
  const CaseConfig c = with({"controllers.sofc.sofc.gamma=3"});
  for (const CaseConfig* cfg : {&a, &b, &c}) {
    EXPECT_EQ(cfg->find("sofc")->config.sofc.gamma, std::vector<double>{3.0});
    EXPECT_EQ(cfg->find("sfrbfnc")->config.sofc.gamma, std::vector<double>{0.7}) << "only sofc";
  }
  EXPECT_EQ(a.overrides, parse_overrides({"controllers.sofc.gamma=3"})) << "kept for the manifest";
}

TEST(Overrides, CaseWideParametersReachEveryController) {
  const CaseConfig cfg = with({"parameters.sofc.varsigma=0.2", "parameters.sofc.gamma=[1, 2, 3, 4, 5]"});
  for (const char* name : {"sofc", "sfrbfnc"}) {
    EXPECT_EQ(cfg.find(name)->config.sofc.varsigma, std::vector<double>{0.2}) << name;
    EXPECT_EQ(cfg.find(name)->config.sofc.gamma, (std::vector<double>{1, 2, 3, 4, 5})) << name;
  }
}

TEST(Overrides, CaseKeysListElementsAndTheLastOneWins) {
  const CaseConfig cfg = with({"seed=5", "trajectory.period_s=3", "trajectory.amplitude[1]=20",
                               "controllers.sofc.cycles=3", "plant.friction=false", "seed=6"});
  EXPECT_EQ(cfg.seed, 6u);
  EXPECT_DOUBLE_EQ(cfg.trajectory.period_s, 3.0);
  EXPECT_DOUBLE_EQ(cfg.trajectory.amplitude[1], 20.0);
  EXPECT_DOUBLE_EQ(cfg.trajectory.amplitude[0], 40.0) << "the other elements stay";
  EXPECT_EQ(cfg.find("sofc")->cycles, 3);
  EXPECT_FALSE(cfg.plant.friction);
}

TEST(Overrides, ActuatorKeysEditTheActuatorFile) {
  const CaseConfig cfg = with({"plant.actuators.J1.motor.kt=0.04", "plant.actuators.J3.transmission.backlash=0"});
  const model::ActuatorSet a = load_case_actuators(cfg);
  EXPECT_DOUBLE_EQ(a[0].kt, 0.04);
  EXPECT_DOUBLE_EQ(a[1].kt, 0.053) << "J2 keeps the file's value";
  EXPECT_DOUBLE_EQ(a[2].backlash, 0.0);
}

TEST(Overrides, BadValuesAreRefusedWithTheFilesOwnProblem) {
  const ConfigError e = refused({"controllers.sofc.gamma=-1"});
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "controllers.sofc.gamma");
  EXPECT_EQ(e.value(), "-1");
  EXPECT_EQ(e.problem(),
            file_problem("sofc: {cycles: 5, long_run_cycles: 10}",
                         "sofc: {cycles: 5, long_run_cycles: 10, parameters: {sofc: {gamma: -1}}}", "gamma"));
  EXPECT_NE(e.problem().find("must be"), std::string::npos) << "names the bound: " << e.what();

  const ConfigError noise = refused({"plant.encoder_noise_counts=1e300"});
  EXPECT_EQ(noise.field(), "plant.encoder_noise_counts");
  EXPECT_EQ(noise.problem(), file_problem("encoder_noise_counts: 0.0", "encoder_noise_counts: 1e300", "noise"));

  const ConfigError kt = refused({"plant.actuators.J1.motor.kt=-0.04"});
  EXPECT_EQ(kt.file(), "--set");
  EXPECT_EQ(kt.field(), "plant.actuators.J1.motor.kt");
  EXPECT_NE(kt.problem().find("must be"), std::string::npos) << kt.what();
}

TEST(Overrides, UnknownKeysAndPlacesAreRefused) {
  for (const char* key : {"controllers.sofc.gama=3", "trajectroy.period_s=3", "plant.frction=true",
                          "controllers.nosuch.gamma=3", "plant.actuators.J9.motor.kt=0.1", "plant.actuators.J1=1",
                          "trajectory.amplitude[9]=1", "seed.x=1", "seed=[1", "controllers.sofc.cycles=0"}) {
    const ConfigError e = refused({key});
    EXPECT_EQ(e.file(), "--set") << key << ": " << e.what();
    EXPECT_EQ(override_text({e.field(), e.value()}), key) << e.what();
  }
}

TEST(Overrides, ARuleAcrossFieldsNamesTheOverrides) {
  // 300 Hz does not divide into 0.5 ms physics steps: the file's check, at plant.physics_dt.
  const ConfigError e = refused({"control_rate_hz=300"});
  EXPECT_EQ(e.field(), "plant.physics_dt");
  EXPECT_NE(std::string(e.what()).find("with --set control_rate_hz=300"), std::string::npos) << e.what();
}

TEST(Overrides, EveryControllerSchemaKeyIsReachable) {
  // Each key of the schema that a file may hold is an override of controller sofc.
  const auto& schema = control::controller_schema();
  std::size_t tried = 0;
  for (const auto& p : schema.parameters()) {
    if (!p.spec.set_by.empty()) continue;
    const std::string value = schema.get_text(with({}).find("sofc")->config, p.spec.key);
    EXPECT_NO_THROW(with({"controllers.sofc." + p.spec.key + "=" + value})) << p.spec.key << "=" << value;
    ++tried;
  }
  EXPECT_GT(tried, 40u);
}

}  // namespace
}  // namespace armbench::experiment

namespace armbench::experiment {
namespace {

TEST(Overrides, ListElementsOnTheWayToAKey) {
  // rt.yaml's axes are a list of mappings: rt.axes[1].max_speed edits the second one only.
  YAML::Node tree = YAML::Load("axes: [{name: J1, max_speed: 1}, {name: J2, max_speed: 2}]\ncard: 0\n");
  apply_overrides(tree, parse_overrides({"rt.axes[1].max_speed=100", "rt.card=1"}), OverrideDocument::Hardware,
                  YAML::Node());
  EXPECT_EQ(tree["axes"][1]["max_speed"].as<double>(), 100.0);
  EXPECT_EQ(tree["axes"][0]["max_speed"].as<double>(), 1.0);
  EXPECT_EQ(tree["card"].as<int>(), 1);
  for (const char* bad : {"rt.axes[5].max_speed=1", "rt.card[0].x=1", "rt.card.x=1", "rt.axes[x].max_speed=1"}) {
    YAML::Node t = YAML::Clone(tree);
    try {
      apply_overrides(t, parse_overrides({bad}), OverrideDocument::Hardware, YAML::Node());
      ADD_FAILURE() << "accepted " << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), "--set") << e.what();
      EXPECT_EQ(override_text({e.field(), e.value()}), bad) << e.what();
    }
  }
}

TEST(Overrides, HardwareKeysAreArmbenchRtsAlone) {
  EXPECT_EQ(document_of({"rt.start_tolerance", "2"}), OverrideDocument::Hardware);
  EXPECT_EQ(document_of({"trajectory.period_s", "2"}), OverrideDocument::Case);
  const ConfigError e = refused({"rt.start_tolerance=2"});
  EXPECT_EQ(e.field(), "rt.start_tolerance");
  EXPECT_NE(e.problem().find("only armbench-rt"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace armbench::experiment
