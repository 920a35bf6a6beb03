// `armbench readings` and its health figures (docs/readings.md, protocol step 3): the figures
// count what they say on synthetic samples, the command writes a deterministic comparison, and a
// bad readings file fails cleanly, naming file and field, leaving nothing behind.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "experiment/readings_health.hpp"
#include "test_support.hpp"

using namespace armbench::experiment;
using namespace armbench::experiment::testing;

namespace {

int run_armbench(const std::string& args, const std::filesystem::path& dir, std::string* err_text = nullptr) {
  const auto err = dir / "stderr.txt";
  const std::string cmd = std::string(ARMBENCH_EXE) + " " + args + " > /dev/null 2> '" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  if (err_text) *err_text = read_text(err);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string readings_text(const std::string& extra_key = "") {
  return "base_case: case1.yaml\ncycles: 2\nreadings:\n"
         "  - id: R8\n    title: LM trains\n    controllers: [sfrbfnc]\n" +
         extra_key +
         "    candidates:\n"
         "      - {name: all, verdict: text, parameters: {rbfn: {train: all}}}\n"
         "      - {name: weights, chosen: true, trace: true, verdict: ours, parameters: {rbfn: {train: weights}}}\n";
}

}  // namespace

TEST(ReadingsHealth, CountsSaturationMuAtBoundAndCollapsedWidths) {
  armbench::control::ControllerConfig cfg;
  cfg.paper_joints = 1;
  cfg.rbfn.hidden = 2;
  HealthRecorder rec(cfg, true);
  armbench::control::NetworkState net;
  net.theta = Eigen::VectorXd::Zero(2 + 2 * 2 + 2);
  net.theta[6] = cfg.rbfn.min_width;  // one width collapsed
  net.theta[7] = 5.0;
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 10; ++k) {
      const double u = k < 5 ? 1.99 : 0.1 * c;  // half the samples at the 2 V bound
      rec.add_sample(&u, k < 8 ? 0.5 : 0.0, k == 0 ? cfg.rbfn.mu_max : 0.01);
    }
    rec.end_cycle(net, {});
  }
  const HealthFigures h = rec.figures();
  EXPECT_DOUBLE_EQ(h.saturated_fraction, 0.5);
  EXPECT_DOUBLE_EQ(h.active_fraction, 0.8);
  EXPECT_DOUBLE_EQ(h.mu_at_max_fraction, 0.1);
  EXPECT_EQ(h.widths_at_min, 1);
  EXPECT_NEAR(h.change_first_last, std::sqrt(5 * 0.01 / 10.0), 1e-12);
  EXPECT_EQ(network_verdict(h), "fail H1 H2 H3 H4");
}

TEST(ReadingsCli, WritesADeterministicComparisonWithTraces) {
  const auto dir = scratch("readings_ok");
  write_text(dir / "case1.yaml", case_text("case1"));
  write_text(dir / "readings.yaml", readings_text());
  const std::string args = "readings --readings '" + (dir / "readings.yaml").string() + "' --quiet --out ";
  ASSERT_EQ(run_armbench(args + "'" + (dir / "a").string() + "'", dir), 0);
  ASSERT_EQ(run_armbench(args + "'" + (dir / "b").string() + "' --jobs 1", dir), 0);
  const std::string csv = read_text(dir / "a/readings.csv");
  EXPECT_EQ(csv, read_text(dir / "b/readings.csv")) << "same input, same bytes, whatever the job count";
  EXPECT_NE(csv.find("R8,LM trains,weights,yes,sfrbfnc"), std::string::npos) << csv;
  EXPECT_NE(read_text(dir / "a/readings.md").find("| R8 LM trains | all |"), std::string::npos);
  const std::string trace = read_text(dir / "a/network_R8_weights.csv");
  EXPECT_EQ(trace.rfind("cycle,k,t,u_R1", 0), 0u);
  EXPECT_NE(trace.find("\n2,900,"), std::string::npos) << "two cycles of 901 samples";
  EXPECT_FALSE(std::filesystem::exists(dir / "a/network_R8_all.csv")) << "only the traced candidates";
}

TEST(ReadingsCli, BadReadingsFileFailsCleanly) {
  const auto dir = scratch("readings_bad");
  write_text(dir / "case1.yaml", case_text("case1"));
  write_text(dir / "readings.yaml", readings_text("    colour: blue\n"));
  std::string err;
  EXPECT_EQ(run_armbench("readings --readings '" + (dir / "readings.yaml").string() + "' --quiet --out '" +
                             (dir / "out").string() + "'",
                         dir, &err),
            2);
  EXPECT_NE(err.find("readings.yaml"), std::string::npos) << err;
  EXPECT_NE(err.find("colour"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(ReadingsCli, SetEditsTheBaseCaseAndIsNamedInTheReport) {
  const auto dir = scratch("readings_set");
  write_text(dir / "case1.yaml", case_text("case1"));
  write_text(dir / "readings.yaml", readings_text());
  const std::string args = "readings --readings '" + (dir / "readings.yaml").string() + "' --quiet --jobs 1 --out ";
  ASSERT_EQ(run_armbench(args + "'" + (dir / "plain").string() + "'", dir), 0);
  ASSERT_EQ(run_armbench(args + "'" + (dir / "set").string() + "' --set controllers.sfrbfnc.sofc.gamma=0.05", dir), 0);
  EXPECT_NE(read_text(dir / "plain/readings.csv"), read_text(dir / "set/readings.csv"))
      << "a smaller learning rate changes what the candidates learn";
  EXPECT_NE(
      read_text(dir / "set/readings.md").find("with `--set controllers.sfrbfnc.sofc.gamma=0.05` on the base case"),
      std::string::npos);
  EXPECT_EQ(read_text(dir / "plain/readings.md").find("--set"), std::string::npos);
  std::string err;
  EXPECT_EQ(run_armbench(args + "'" + (dir / "bad").string() + "' --set controllers.sfrbfnc.sofc.gamma=-1", dir, &err),
            2);
  EXPECT_NE(err.find("--set: field 'controllers.sfrbfnc.sofc.gamma' = '-1'"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}
