// The identified model (models/rvm1_slide.identified.actuators.yaml, issue 11): it loads, its
// plant holds the arm against gravity and stays finite and deterministic under commands, its
// fitted values lie inside the spec's bounds, and a small identification re-run from the committed
// spec (experiments/identify/paper_sofc.yaml, started at the identified model) lands within 10 %
// of the committed objective (models/identification/report.md).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "identify/identification.hpp"
#include "identify_fixtures.hpp"
#include "model/robot_model.hpp"
#include "plant/robot_plant.hpp"

namespace {
using namespace armbench;
using identify::testing::read_text;
using identify::testing::replace_once;
using identify::testing::scratch;
using identify::testing::source_dir;
using identify::testing::write_text;

std::filesystem::path identified_file() { return source_dir() / "models/rvm1_slide.identified.actuators.yaml"; }
const std::array<double, 6> kHome{0, 0, 20, -30, 10, 0};  // mm, deg

plant::RobotPlant identified_plant() {
  static const model::RobotModel robot = model::load_urdf((source_dir() / "models/rvm1_slide.urdf").string());
  return plant::RobotPlant(robot, model::load_actuators(identified_file().string()), plant::PlantOptions{});
}

TEST(IdentifiedModel, LoadsWithTheFittedAmplifierModes) {
  const model::ActuatorSet a = model::load_actuators(identified_file().string());
  for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(a[j].amplifier_mode, model::AmplifierMode::Velocity) << "J" << j + 1;
  // Inside the spec's documented bounds (models/README.md, "Identification bounds").
  EXPECT_GE(a[0].screw_lead, 0.005);
  EXPECT_LE(a[0].screw_lead, 0.020);
  EXPECT_GE(a[0].current_limit, 2.0);
  EXPECT_LE(a[0].current_limit, 20.0);
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_GE(a[j].velocity_gain, 5.0) << j;
    EXPECT_LE(a[j].velocity_gain, 100.0) << j;
  }
  for (std::size_t j = 1; j < 4; ++j) {
    EXPECT_GE(a[j].rotor_inertia, 1.1e-5 * (1 - 1e-9)) << j;
    EXPECT_LE(a[j].rotor_inertia, 2.1e-5 * (1 + 1e-9)) << j;
  }
}

TEST(IdentifiedModel, ZeroCommandHoldsTheArmAgainstGravity) {
  auto p = identified_plant();
  p.reset(kHome);
  p.set_voltage(std::array<double, 6>{});
  std::array<double, 6> q0{}, q1{};
  p.measured_positions(q0);
  p.advance(2.0);
  p.measured_positions(q1);
  // The velocity loops (J1-J4) and the geared voltage drive (J5) hold within a tenth of a degree.
  for (std::size_t j = 0; j < 6; ++j) EXPECT_LT(std::abs(q1[j] - q0[j]), 0.1) << "J" << j + 1;
}

TEST(IdentifiedModel, CommandedMotionIsFiniteBoundedAndDeterministic) {
  auto run = [] {
    auto p = identified_plant();
    p.reset(kHome);
    std::array<double, 6> q{};
    for (int k = 0; k < 400; ++k) {  // 2 s of +-3 V square commands at 2.5 Hz on every drive
      const double u = (k / 40) % 2 == 0 ? 3.0 : -3.0;
      p.set_voltage(std::array<double, 6>{u, u, u, u, u, 0});
      p.advance(0.005);
    }
    p.measured_positions(q);
    return q;
  };
  const auto a = run(), b = run();
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_TRUE(std::isfinite(a[j])) << j;
    EXPECT_LT(std::abs(a[j] - kHome[j]), 200.0) << "J" << j + 1;  // no run-away (mm / deg)
    EXPECT_EQ(a[j], b[j]) << j;
  }
}

double committed_objective() {
  const std::string report = read_text(source_dir() / "models/identification/report.md");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(report, m, std::regex(R"(\*\*([0-9.eE+-]+)\*\* after)")));
  return std::stod(m[1]);
}

TEST(IdentifiedModel, SmallReIdentificationLandsWithinTenPercentOfTheCommittedObjective) {
  const auto dir = scratch("identified_model_rerun");
  std::string spec = read_text(source_dir() / "experiments/identify/paper_sofc.yaml");
  for (const char* c : {"case1", "case2", "case3"}) {
    const std::string name = std::string(c) + ".yaml";
    write_text(dir / name, identify::testing::case_text(c));
    std::string from = "case: ../", to = "case: ";
    from.append(name);
    to.append((dir / name).string());
    spec = replace_once(spec, from, to);
  }
  spec = std::regex_replace(spec, std::regex(R"(optimizer: \{[^}]*\})"),
                            "optimizer: {seed: 1, design: 1, starts: 1, local: bobyqa, local_evaluations: 2}");
  std::string with_model = "model: {actuators: ";  // built by append: no -Wrestrict false positive
  with_model.append(identified_file().string()).append("}\n").append(spec);
  spec = with_model;
  write_text(dir / "spec.yaml", spec);
  identify::IdentifyOptions o;
  o.spec = dir / "spec.yaml";
  o.out = dir / "out";
  o.quiet = true;
  const identify::IdentifySummary s = identify::run_identification(o);
  const double committed = committed_objective();
  EXPECT_NEAR(s.objective_before, committed, 0.10 * committed);
  EXPECT_LE(s.objective_after, 1.10 * committed);
}

}  // namespace
