// The runner on the simulated robot: determinism (also across thread counts), bad input through
// the CLI (non-zero exit, clear message, no results directory left), and the regression gate
// biting on a deliberately degraded controller.
#include <gtest/gtest.h>

#include <cstdlib>

#include "experiment/case_runner.hpp"
#include "experiment/thresholds.hpp"
#include "test_support.hpp"

namespace armbench::experiment {
namespace {

using testing::case_text;
using testing::read_text;
using testing::replace_once;
using testing::scratch;
using testing::source_dir;
using testing::write_text;

TEST(Runner, SameConfigGivesByteIdenticalMetricsAcrossRunsAndThreadCounts) {
  const auto dir = scratch("determinism");
  RunOptions o;
  o.controllers = {"sofc", "sfrbfnc", "pid"};
  o.cycles = 2;
  o.quiet = true;
  o.jobs = 2;
  o.out = dir / "a";
  run_case(source_dir() / "experiments/case1.yaml", o);
  o.out = dir / "b";
  run_case(source_dir() / "experiments/case1.yaml", o);
  o.out = dir / "c";
  o.jobs = 1;
  run_case(source_dir() / "experiments/case1.yaml", o);
  const std::string a = read_text(dir / "a/metrics.csv");
  ASSERT_GT(a.size(), 500u);
  EXPECT_EQ(a, read_text(dir / "b/metrics.csv"));
  EXPECT_EQ(a, read_text(dir / "c/metrics.csv"));
  EXPECT_EQ(read_text(dir / "a/timeseries_sfrbfnc_c2.csv"), read_text(dir / "c/timeseries_sfrbfnc_c2.csv"));
  EXPECT_EQ(read_text(dir / "a/learned_sofc.txt"), read_text(dir / "c/learned_sofc.txt"));
  // Learning carries over: cycle 2 differs from cycle 1 for a learning controller.
  EXPECT_NE(read_text(dir / "a/timeseries_sofc_c1.csv"), read_text(dir / "a/timeseries_sofc_c2.csv"));
}

TEST(Runner, LaterCaseStartsFromLearnedState) {
  const auto dir = scratch("chain");
  RunOptions o;
  o.controllers = {"sofc"};
  o.cycles = 1;
  o.quiet = true;
  o.out = dir / "case1";
  run_case(source_dir() / "experiments/case1.yaml", o);
  o.out = dir / "case2";
  const CaseResult from_case1 = run_case(source_dir() / "experiments/case2.yaml", o);
  // From an empty table instead: a different result.
  std::string t = case_text("case2");
  replace_once(t, "initial_state_from: case1", "");
  write_text(dir / "case2_fresh.yaml", t);
  o.out = dir / "fresh";
  run_case(dir / "case2_fresh.yaml", o);
  EXPECT_NE(read_text(dir / "case2/metrics.csv"), read_text(dir / "fresh/metrics.csv"));
  EXPECT_NE(read_text(dir / "case2/manifest.json").find("learned_sofc.txt"), std::string::npos)
      << "the learned-state file read is hashed in the manifest";
}

struct CliResult {
  int exit_code;
  std::string stderr_text;
};

CliResult run_cli(const std::string& args, const std::filesystem::path& dir) {
  const auto err = dir / "stderr.txt";
  const std::string cmd = std::string(ARMBENCH_EXE) + " " + args + " > /dev/null 2> '" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, read_text(err)};
}

void expect_clean_failure(const std::string& tag, const std::string& from, const std::string& to,
                          const std::string& expect_in_message, const std::string& case_name = "case2") {
  const auto dir = scratch("cli_" + tag);
  std::string t = case_text(case_name);
  replace_once(t, "initial_state_from: case1", "");
  if (!from.empty()) replace_once(t, from, to);
  write_text(dir / "bad.yaml", t);
  const CliResult r = run_cli("run '" + (dir / "bad.yaml").string() + "' --out '" + (dir / "out").string() +
                                  "' --quiet --no-render --controllers pid",
                              dir);
  EXPECT_NE(r.exit_code, 0) << tag;
  EXPECT_NE(r.stderr_text.find((dir / "bad.yaml").string()), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find(expect_in_message), std::string::npos) << r.stderr_text;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "bad.yaml" || name == "stderr.txt") << "left behind: " << name;
  }
}

TEST(RunnerCli, UnknownKeyFailsCleanly) { expect_clean_failure("key", "seed: 1", "seed: 1\nsed: 2", "'sed'"); }
TEST(RunnerCli, WrongTypeFailsCleanly) {
  expect_clean_failure("type", "move_s: 2.5", "move_s: [2.5]", "'trajectory.move_s'");
}
TEST(RunnerCli, MissingFileFailsCleanly) {
  expect_clean_failure("file", "rvm1_slide.actuators.yaml", "gone.yaml", "'model.actuators'");
}
TEST(RunnerCli, NegativeRateFailsCleanly) {
  expect_clean_failure("rate", "control_rate_hz: 200", "control_rate_hz: -1", "'control_rate_hz'");
}
TEST(RunnerCli, UnreachablePointFailsCleanly) {
  expect_clean_failure("reach", "start_mm: [300, -240, 300]", "start_mm: [900, -900, 300]", "unreachable");
}
TEST(RunnerCli, JointLimitsFailCleanly) {
  expect_clean_failure("limits", "interpolation: joint_cubic", "interpolation: straight_line", "'trajectory'");
}
TEST(RunnerCli, MissingLearnedStateFailsCleanly) {
  const auto dir = scratch("cli_state");
  const CliResult r = run_cli("run '" + (source_dir() / "experiments/case2.yaml").string() + "' --out '" +
                                  (dir / "case2").string() + "' --quiet --no-render",
                              dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("initial_state_from"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(dir / "case2"));
}
TEST(RunnerCli, ExistingResultsSurviveAFailedRun) {
  const auto dir = scratch("cli_keep");
  write_text(dir / "out/metrics.csv", "previous");
  write_text(dir / "out/manifest.json", R"({"armbench_output": "run"})");
  std::string t = case_text("case2");
  replace_once(t, "move_s: 2.5", "move_s: -2.5");
  write_text(dir / "bad.yaml", t);
  const CliResult r =
      run_cli("run '" + (dir / "bad.yaml").string() + "' --out '" + (dir / "out").string() + "' --force --quiet", dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(read_text(dir / "out/metrics.csv"), "previous");
}

// The --out policy through the program (output_policy.hpp): a quick PID run of Case 1.
std::string quick_run(const std::filesystem::path& case_file, const std::filesystem::path& out) {
  return "run '" + case_file.string() + "' --out '" + out.string() +
         "' --controllers pid --cycles 1 --quiet --no-render";
}

TEST(RunnerCli, OutPolicyRefusesAUsersDirectoryAndTouchesNothing) {
  const auto dir = scratch("cli_out_user");
  write_text(dir / "case1.yaml", case_text("case1"));
  write_text(dir / "mine/notes.txt", "keep me");
  for (const char* force : {"", " --force"}) {
    const CliResult r = run_cli(quick_run(dir / "case1.yaml", dir / "mine") + force, dir);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("not an armbench output"), std::string::npos) << r.stderr_text;
  }
  EXPECT_EQ(read_text(dir / "mine/notes.txt"), "keep me");
  const CliResult f = run_cli(quick_run(dir / "case1.yaml", dir / "mine/notes.txt") + " --force", dir);
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_EQ(read_text(dir / "mine/notes.txt"), "keep me");
  EXPECT_EQ(run_cli(quick_run(dir / "case1.yaml", "/dev/null") + " --force", dir).exit_code, 2);
  EXPECT_TRUE(std::filesystem::exists("/dev/null"));
}

TEST(RunnerCli, OutPolicyRefusesTheCaseFilesOwnDirectory) {
  const auto dir = scratch("cli_out_input");
  write_text(dir / "experiments/case1.yaml", case_text("case1"));
  const CliResult r = run_cli(quick_run(dir / "experiments/case1.yaml", dir / "experiments") + " --force", dir);
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("holds the input"), std::string::npos) << r.stderr_text;
  EXPECT_TRUE(std::filesystem::exists(dir / "experiments/case1.yaml"));
}

TEST(RunnerCli, OutPolicyReplacesAPreviousRunOnlyWithForce) {
  const auto dir = scratch("cli_out_force");
  write_text(dir / "case1.yaml", case_text("case1"));
  ASSERT_EQ(run_cli(quick_run(dir / "case1.yaml", dir / "out"), dir).exit_code, 0);
  const std::string first = read_text(dir / "out/metrics.csv");
  const CliResult again = run_cli(quick_run(dir / "case1.yaml", dir / "out"), dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.stderr_text.find("pass --force"), std::string::npos) << again.stderr_text;
  EXPECT_EQ(run_cli(quick_run(dir / "case1.yaml", dir / "out") + " --force", dir).exit_code, 0);
  EXPECT_EQ(read_text(dir / "out/metrics.csv"), first);
  const CliResult repro = run_cli("reproduce --out '" + (dir / "out").string() +
                                      "' --force --no-render --quiet "
                                      "--experiments '" +
                                      (source_dir() / "experiments").string() + "'",
                                  dir);
  EXPECT_EQ(repro.exit_code, 2) << "a run output is not a reproduction: " << repro.stderr_text;
  EXPECT_EQ(read_text(dir / "out/metrics.csv"), first);
}

TEST(RegressionGate, BitesOnADegradedController) {
  // SOFC with learning switched off (gamma = 0: the rule table stays empty) and a PID with a tenth
  // of its gains, run as Case 1 and checked against the committed bounds of the honest controllers.
  const auto dir = scratch("degraded");
  // On the identified model, whose runs the thresholds were written from.
  std::string t = case_text("case1", "rvm1_slide.identified.actuators.yaml");
  replace_once(t, "sofc: {cycles: 5, long_run_cycles: 10}", "sofc: {cycles: 5, parameters: {sofc: {gamma: 0.0}}}");
  replace_once(t, "  pid: {}", "  pid: {parameters: {pid: {kp: 0.2, ki: 0.4, kd: 0.002}}}");
  write_text(dir / "case1.yaml", t);
  RunOptions o;
  o.controllers = {"sofc", "pid"};
  o.quiet = true;
  o.out = dir / "case1";
  const CaseResult r = run_case(dir / "case1.yaml", o);
  const Thresholds th = load_thresholds(source_dir() / "experiments/thresholds.yaml");
  std::vector<ThresholdCheck> checks;
  for (const ThresholdCheck& c : check_thresholds(th, "case1", r.rows))
    if (c.entry.controller == "sofc" || c.entry.controller == "pid") checks.push_back(c);
  std::map<std::string, int> failures;
  for (const ThresholdCheck& c : checks)
    if (c.found && !c.pass()) ++failures[c.entry.controller];
  std::cout << format_threshold_table(checks);
  EXPECT_GT(failures["pid"], 0) << "a PID at a tenth of its gains must fail the gate";
  EXPECT_GT(failures["sofc"], 0) << "an SOFC that does not learn must fail the gate";
}

}  // namespace
}  // namespace armbench::experiment
