// Metrics, CSV writers, atomic output directories, thresholds, paper comparison and claims, on
// small hand-made inputs whose right answers are computed here by hand.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>

#include "common/config_error.hpp"
#include "control/controller_factory.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/learned_state.hpp"
#include "experiment/manifest.hpp"
#include "experiment/metrics.hpp"
#include "experiment/paper_comparison.hpp"
#include "experiment/results_report.hpp"
#include "experiment/staging_dir.hpp"
#include "experiment/thresholds.hpp"
#include "experiment/timeseries_csv.hpp"
#include "test_support.hpp"

namespace armbench::experiment {
namespace {

using testing::read_text;
using testing::replace_once;
using testing::scratch;
using testing::write_text;

CycleRecord small_record(bool cartesian) {
  CycleRecord r;
  r.controller = "sofc";
  r.cycle = 3;
  r.cartesian = cartesian;
  // Errors on J1: 1, -2, 0.5 -> max 2, rms sqrt((1 + 4 + 0.25) / 3). Commands on J1: 0, 3, -1 ->
  // tv = 3 + 4 = 7, max 3.
  const double e[3] = {1.0, -2.0, 0.5};
  const double u[3] = {0.0, 3.0, -1.0};
  for (int k = 0; k < 3; ++k) {
    r.t.push_back(0.005 * k);
    JointSample ref{}, meas{}, cmd{}, fz{}, nn{};
    ref[0] = 10.0;
    meas[0] = 10.0 - e[k];
    cmd[0] = u[k];
    fz[0] = u[k] - 0.25;
    nn[0] = 0.25;
    r.reference.push_back(ref);
    r.measured.push_back(meas);
    r.command.push_back(cmd);
    r.fuzzy.push_back(fz);
    r.network.push_back(nn);
    if (cartesian) {
      r.tool_reference.push_back({300.0, -400.0, 350.0});
      r.tool_measured.push_back({300.0 + k, -400.0, 350.0});
    }
  }
  return r;
}

TEST(Metrics, HandComputedValues) {
  const auto rows = compute_metrics("case3", small_record(true));
  ASSERT_EQ(rows.size(), 9u);  // J1..J6, X, Y, Z
  EXPECT_EQ(rows[0].channel, "J1");
  EXPECT_EQ(rows[0].unit, "mm");
  EXPECT_EQ(rows[1].unit, "deg");
  EXPECT_DOUBLE_EQ(rows[0].max_abs_error, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].rms_error, std::sqrt(5.25 / 3.0));
  EXPECT_DOUBLE_EQ(*rows[0].control_tv, 7.0);
  EXPECT_DOUBLE_EQ(*rows[0].control_max_abs, 3.0);
  EXPECT_DOUBLE_EQ(rows[1].max_abs_error, 0.0);
  EXPECT_EQ(rows[6].channel, "X");
  EXPECT_DOUBLE_EQ(rows[6].max_abs_error, 2.0);
  EXPECT_DOUBLE_EQ(rows[6].rms_error, std::sqrt(5.0 / 3.0));
  EXPECT_FALSE(rows[6].control_tv.has_value());
  EXPECT_EQ(format_metrics_row(rows[0]), "case3,sofc,3,false,J1,mm,2.000000,1.322876,7.000000,3.000000");
  EXPECT_EQ(format_metrics_row(rows[6]), "case3,sofc,3,false,X,mm,2.000000,1.290994,,");
  MetricsRow reported = rows[0];
  reported.reported = true;
  EXPECT_EQ(format_metrics_row(reported).substr(0, 20), "case3,sofc,3,true,J1");
}

TEST(Metrics, CsvRoundTripAndExactHeader) {
  const auto dir = scratch("metrics_csv");
  auto rows = compute_metrics("case3", small_record(true));
  rows[2].reported = true;
  write_metrics_csv(dir / "metrics.csv", rows);
  const std::string text = read_text(dir / "metrics.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "case,controller,cycle,reported,channel,error_unit,max_abs_error,rms_error,control_tv_V,control_max_abs_V");
  const auto back = read_metrics_csv(dir / "metrics.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(format_metrics_row(back[i]), format_metrics_row(rows[i]));
  EXPECT_TRUE(back[2].reported);
  EXPECT_FALSE(back[1].reported);
  write_text(dir / "bad.csv", text.substr(0, text.find('\n') + 1) + "case3,sofc,3,yes,J1,mm,1,1,1,1\n");
  try {
    read_metrics_csv(dir / "bad.csv");
    ADD_FAILURE() << "a reported cell other than true/false must be rejected";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("yes"), std::string::npos) << e.what();
  }
}

TEST(Timeseries, HeaderAndValues) {
  const auto dir = scratch("timeseries");
  write_timeseries_csv(dir / timeseries_file_name("sofc", 3), small_record(true));
  const std::string text = read_text(dir / "timeseries_sofc_c3.csv");
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header.rfind("t_s,J1_ref_mm,J1_meas_mm,J1_err_mm,J1_u_V,J1_u_fuzzy_V,J1_u_net_V,J2_ref_deg", 0), 0u)
      << header;
  EXPECT_NE(
      header.find("J6_u_net_V,X_ref_mm,X_meas_mm,X_err_mm,Y_ref_mm,Y_meas_mm,Y_err_mm,Z_ref_mm,Z_meas_mm,Z_err_mm"),
      std::string::npos);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 1 + 36 + 9 - 1);
  // Second data row: t = 0.005, J1 ref 10, meas 12, err -2, u 3, fuzzy 2.75, net 0.25.
  const auto l2 = text.find('\n', text.find('\n') + 1) + 1;
  EXPECT_EQ(text.substr(l2, 66), "0.005000,10.000000,12.000000,-2.000000,3.000000,2.750000,0.250000,");
  EXPECT_EQ(timeseries_header(false).find("X_ref"), std::string::npos);
  EXPECT_NE(timeseries_header(false).find("J3_err_deg"), std::string::npos);
}

TEST(StagingDir, CommitPublishesAndReplaces) {
  const auto dir = scratch("staging");
  const auto out = dir / "case9";
  write_text(out / "old.txt", "old");
  {
    StagingDir s(out);
    EXPECT_NE(s.path(), out);
    EXPECT_EQ(s.path().parent_path(), out.parent_path());
    write_text(s.path() / "new.txt", "new");
    EXPECT_TRUE(std::filesystem::exists(out / "old.txt")) << "the old directory stays until commit";
    s.commit();
  }
  EXPECT_TRUE(std::filesystem::exists(out / "new.txt"));
  EXPECT_FALSE(std::filesystem::exists(out / "old.txt"));
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1u) << "no temporary sibling left";
}

TEST(StagingDir, NoCommitLeavesNothingAndKeepsTheOldDirectory) {
  const auto dir = scratch("staging_fail");
  const auto out = dir / "case9";
  write_text(out / "old.txt", "old");
  try {
    StagingDir s(out);
    write_text(s.path() / "half.txt", "half");
    throw std::runtime_error("simulated failure");
  } catch (const std::runtime_error&) {}
  EXPECT_TRUE(std::filesystem::exists(out / "old.txt"));
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
}

TEST(StagingDir, StaleStagingOfADeadRunIsRemovedALiveOneKept) {
  const auto dir = scratch("staging_stale");
  const auto out = dir / "results";
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a pid whose process is gone, as after a kill -9
  const auto dead = dir / ("results.tmp-" + std::to_string(child) + "-AbC123");
  const auto live = dir / ("results.tmp-" + std::to_string(::getpid()) + "-XyZ789");
  const auto other = dir / "results.tmp-notes";  // not a staging name: never touched
  write_text(dead / "case1/metrics.csv", "half");
  write_text(live / "case1/metrics.csv", "in progress");
  write_text(other / "a.txt", "mine");
  {
    StagingDir s(out);  // cleans up first
    EXPECT_FALSE(std::filesystem::exists(dead));
    EXPECT_TRUE(std::filesystem::exists(live / "case1/metrics.csv"));
  }
  EXPECT_EQ(read_text(other / "a.txt"), "mine");
}

TEST(Manifest, Sha256OfAKnownString) {
  const auto dir = scratch("sha");
  write_text(dir / "abc.txt", "abc");
  EXPECT_EQ(sha256_file(dir / "abc.txt"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_THROW(sha256_file(dir / "none.txt"), std::runtime_error);
}

TEST(Manifest, RecordsArgvProvenanceAndAStableIdentification) {
  const auto dir = scratch("manifest");
  write_text(dir / "in.yaml", "x: 1\n");
  ManifestInputs in;
  in.case_name = "case9";
  in.input_files = {dir / "in.yaml"};
  in.argv = {"build/release/armbench", "run", "case 9.yaml", "--seed", "7"};
  in.resolved_configuration = {{"plant", {{"physics_dt", 0.0005}}}};
  const nlohmann::json m = make_manifest(in);
  EXPECT_EQ(m.at("tool"), "armbench");
  EXPECT_EQ(m.at("format_version"), kManifestFormatVersion);
  EXPECT_EQ(m.at("argv").get<std::vector<std::string>>(), in.argv);
  EXPECT_EQ(m.at("command_line"), "build/release/armbench run 'case 9.yaml' --seed 7");
  EXPECT_TRUE(m.at("git").contains("describe"));
  EXPECT_EQ(m.at("git_commit"), m.at("git").at("commit"));
  EXPECT_FALSE(m.at("build").at("compiler").get<std::string>().empty());
  EXPECT_GE(m.at("machine").at("logical_cores").get<int>(), 1);
  EXPECT_EQ(m.at("resolved_configuration").at("plant").at("physics_dt"), 0.0005);
  EXPECT_EQ(m.at("armbench_version"), m.at("build").at("armbench_version"));
}

TEST(CliSupport, CommandLineQuotesWhatAShellWouldSplit) {
  EXPECT_EQ(join_command_line({"armbench", "run", "a b.yaml", "it's", "--out", "x/y", ""}),
            "armbench run 'a b.yaml' 'it'\\''s' --out x/y ''");
}

std::vector<MetricsRow> learning_rows(const std::string& controller, const std::vector<double>& j3_rms) {
  std::vector<MetricsRow> rows;
  for (std::size_t c = 0; c < j3_rms.size(); ++c)
    for (const char* ch : {"J1", "J2", "J3", "J4", "J5"})
      rows.push_back({"case1", controller, static_cast<int>(c + 1), ch, std::string(ch) == "J1" ? "mm" : "deg",
                      4.0 * j3_rms[c], j3_rms[c], 1.0, 1.0});
  return rows;
}

TEST(PaperComparison, CyclesToReasonable) {
  // best 0.10 at cycle 6; 1.1 x best = 0.11: first cycle at or below is cycle 4 (0.105).
  const auto rows = learning_rows("sofc", {1.0, 0.5, 0.2, 0.105, 0.12, 0.10, 0.1, 0.1, 0.1, 0.1});
  EXPECT_EQ(cycles_to_reasonable(rows, "sofc", {"J1", "J2", "J3", "J4", "J5"}), 4);
  EXPECT_EQ(cycles_to_reasonable(learning_rows("pid", {0.3}), "pid", {"J3"}), std::nullopt);
}

TEST(PaperComparison, ClaimsFollowTheNumbers) {
  std::vector<MetricsRow> c1 = learning_rows("sofc", {1.0, 0.5, 0.2, 0.12, 0.1, 0.1});
  const auto f = learning_rows("sfrbfnc", {0.5, 0.05, 0.05, 0.05, 0.05, 0.05});
  c1.insert(c1.end(), f.begin(), f.end());
  const std::vector<CaseRun> runs = {{"case1", c1, {{"sofc", 5}, {"sfrbfnc", 2}}}};
  const auto claims = evaluate_claims(runs);
  bool saw_j3_max = false, saw_cycles = false;
  for (const ClaimResult& c : claims) {
    if (c.id == "case1.J3.max") {
      saw_j3_max = true;
      EXPECT_TRUE(c.evaluated);
      EXPECT_TRUE(c.holds) << c.numbers;  // 0.2 (sfrbfnc c2) < 0.4 (sofc c5)
      EXPECT_NE(c.numbers.find("0.200000"), std::string::npos) << c.numbers;
    }
    if (c.id == "case1.cycles") {
      saw_cycles = true;
      EXPECT_TRUE(c.holds) << c.numbers;  // sfrbfnc 2 < sofc 5
    }
    if (c.id.rfind("case2", 0) == 0) {
      EXPECT_FALSE(c.evaluated) << "no case2 in the run";
    }
  }
  EXPECT_TRUE(saw_j3_max && saw_cycles);
  // claims.csv: the same numbers as numeric columns and a boolean verdict.
  const std::string csv = claims_csv(claims);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "claim,case,channel,metric,statement,unit,sofc,sfrbfnc,sofc_cycle,sfrbfnc_cycle,holds");
  EXPECT_NE(csv.find("\ncase1.J3.max,case1,J3,max_abs_error,\"SFRBFNC max error < SOFC max error (case1 J3)\",deg,"
                     "0.400000,0.200000,5,2,true\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\ncase2.J1.max,case2,J1,max_abs_error,\"SFRBFNC max error < SOFC max error (case2 J1)\",,,,,,\n"),
            std::string::npos)
      << "a claim that could not be evaluated has empty numbers and an empty verdict\n"
      << csv;
  const auto cmp = compare_with_paper(runs);
  const auto it = std::find_if(cmp.begin(), cmp.end(), [](const ComparisonRow& r) {
    return r.case_name == "case1" && r.controller == "sfrbfnc" && r.metric == "rms_error";
  });
  ASSERT_NE(it, cmp.end());
  EXPECT_DOUBLE_EQ(*it->ours, 0.05);
  EXPECT_DOUBLE_EQ(*it->ratio, 0.05 / 0.0068);
  EXPECT_EQ(paper_results().size(), 16u);  // 8 channel rows x 2 controllers
}

TEST(PaperComparison, ClaimThatDoesNotHoldIsReportedAsSuch) {
  std::vector<MetricsRow> c1 = learning_rows("sofc", {0.1, 0.1, 0.1, 0.1, 0.1});
  const auto f = learning_rows("sfrbfnc", {0.3, 0.3});
  c1.insert(c1.end(), f.begin(), f.end());
  const auto claims = evaluate_claims({{"case1", c1, {{"sofc", 5}, {"sfrbfnc", 2}}}});
  for (const ClaimResult& c : claims) {
    if (c.id == "case1.J3.rms") {
      EXPECT_TRUE(c.evaluated);
      EXPECT_FALSE(c.holds);
    }
  }
}

TEST(Thresholds, GeneratedFileLoadsAndGates) {
  const auto dir = scratch("thresholds");
  const auto rows = compute_metrics("case3", small_record(true));
  const std::string yaml = make_thresholds_yaml({{"case3", rows, {{"sofc", 3}}}}, 1.5, 1e-3);
  write_text(dir / "t.yaml", yaml);
  const Thresholds t = load_thresholds(dir / "t.yaml");
  EXPECT_DOUBLE_EQ(t.margin, 1.5);
  ASSERT_EQ(t.entries.size(), 9u);
  EXPECT_DOUBLE_EQ(t.entries[0].max_bound, 3.0);   // 1.5 x 2
  EXPECT_DOUBLE_EQ(t.entries[1].max_bound, 1e-3);  // floor for an error of 0
  auto checks = check_thresholds(t, "case3", rows);
  EXPECT_TRUE(std::all_of(checks.begin(), checks.end(), [](const ThresholdCheck& c) { return c.pass(); }));
  // Twice the error on J1 exceeds the 1.5x bound.
  auto worse = rows;
  worse[0].max_abs_error *= 2.0;
  checks = check_thresholds(t, "case3", worse);
  EXPECT_FALSE(checks[0].pass());
  EXPECT_NE(format_threshold_table(checks).find("FAIL"), std::string::npos);
  // A run without the gated rows fails too.
  checks = check_thresholds(t, "case3", {});
  EXPECT_FALSE(checks[0].pass());
}

TEST(ResultsReport, SplicePreservesOthersText) {
  const std::string a = splice_generated_section("# Results\n\nfigures here\n", "TABLE 1\n");
  EXPECT_NE(a.find("figures here"), std::string::npos);
  EXPECT_NE(a.find("TABLE 1"), std::string::npos);
  const std::string b = splice_generated_section(a + "\nmore by the renderer\n", "TABLE 2\n");
  EXPECT_EQ(b.find("TABLE 1"), std::string::npos);
  EXPECT_NE(b.find("TABLE 2"), std::string::npos);
  EXPECT_NE(b.find("figures here"), std::string::npos);
  EXPECT_NE(b.find("more by the renderer"), std::string::npos);
}

// A malformed learned-state file is a ConfigError naming the file, the line of the offending value
// and the case file's field that asked for it (issue 12); nothing is read from a non-regular file.
TEST(LearnedStateFile, AMalformedFileNamesItselfItsLineAndTheCaseField) {
  const auto dir = scratch("learned_state_file");
  control::ControllerConfig cfg;
  cfg.kind = control::ControllerKind::Sofc;
  auto c = control::make_controller(cfg);
  save_learned_state_file(*c, dir / "learned_sofc.txt");
  std::string text = read_text(dir / "learned_sofc.txt");
  // Lines: header, name, "joints 2", "6 5", "rule_table_J1 49", then its values from line 6.
  replace_once(text, "rule_table_J1 49\n0 ", "rule_table_J1 49\n7 ");
  write_text(dir / "bad.txt", text);
  try {
    load_learned_state_file(*c, dir / "bad.txt", "case2.yaml", 12, "initial_state_from");
    FAIL() << "accepted a consequent of 7 on a universe of +-1";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), (dir / "bad.txt").string());
    EXPECT_EQ(e.line(), 6);
    const std::string what = e.what();
    EXPECT_NE(what.find("section 'rule_table_J1': value 0 = 7 is outside +-1"), std::string::npos) << what;
    EXPECT_NE(what.find("loaded for case2.yaml:12 field 'initial_state_from'"), std::string::npos) << what;
  }
  write_text(dir / "trailing.txt", read_text(dir / "learned_sofc.txt") + "\n\nextra\n");
  try {
    load_learned_state_file(*c, dir / "trailing.txt", "case2.yaml", 12, "initial_state_from");
    FAIL() << "accepted content after 'end'";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 3);
    EXPECT_NE(std::string(e.what()).find("'extra' after 'end'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_learned_state_file(*c, "/dev/zero", "case2.yaml", 12, "initial_state_from"), ConfigError);
  EXPECT_THROW(load_learned_state_file(*c, dir / "absent.txt", "case2.yaml", 12, "initial_state_from"), ConfigError);
  EXPECT_NO_THROW(load_learned_state_file(*c, dir / "learned_sofc.txt", "case2.yaml", 12, "initial_state_from"));
}

}  // namespace
}  // namespace armbench::experiment
