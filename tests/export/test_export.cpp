// armbench export (src/export): the .fis and .fll files evaluate, in fuzzylite, to the core's fuzzy
// law on a grid; results.mat reads back with matio to the run's numbers; the --out policy holds.
#include <fl/Headers.h>
#include <gtest/gtest.h>
#include <matio.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "common/config_error.hpp"
#include "control/fuzzy/rule_base.hpp"
#include "experiment/case_config.hpp"
#include "experiment/output_policy.hpp"
#include "export/controller_fuzzy_systems.hpp"
#include "export/run_export.hpp"

namespace fs = std::filesystem;
using namespace armbench;

namespace {

const fs::path kSource = ARMBENCH_SOURCE_DIR;

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Case 2's controller `name` with its committed learned state (results/case2).
std::vector<exporting::FuzzyJointSystem> systems_of(const std::string& name) {
  const auto cfg = experiment::load_case(kSource / "experiments" / "case2.yaml");
  return exporting::controller_fuzzy_systems(cfg.find(name)->config, name,
                                             read(kSource / "results" / "case2" / ("learned_" + name + ".txt")));
}

/// fuzzylite's output for (E, EC) against the core's defuzzify(fire_rules) on a 61 x 61 grid over
/// 1.5 times the universe; `saturate`: give the engine saturated inputs (the .fis's contract).
double worst_difference(fl::Engine& engine, const exporting::FuzzyJointSystem& s, bool saturate) {
  const double L = s.universe_limit;
  double worst = 0.0;
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double E = -1.5 * L + 3.0 * L * i / 60.0, EC = -1.5 * L + 3.0 * L * j / 60.0;
      engine.setInputValue("E", saturate ? std::clamp(E, -L, L) : E);
      engine.setInputValue("EC", saturate ? std::clamp(EC, -L, L) : EC);
      engine.process();
      const double core = control::defuzzify(s.table, control::fire_rules(E, EC, L));
      worst = std::max(worst, std::abs(engine.getOutputValue("dU") - core));
    }
  }
  return worst;
}

TEST(FuzzyExport, FisAndFllEvaluateToTheCoreOnAGrid) {
  for (const std::string name : {"sofc", "sfrbfnc", "flc"}) {
    const auto systems = systems_of(name);
    ASSERT_EQ(systems.size(), 5u) << name;
    for (const auto& s : systems) {
      std::unique_ptr<fl::Engine> fis(fl::FisImporter().fromString(exporting::to_fis(s)));
      std::unique_ptr<fl::Engine> fll(fl::FllImporter().fromString(exporting::to_fll(s)));
      std::string why;
      ASSERT_TRUE(fis->isReady(&why)) << s.name << ": " << why;
      ASSERT_TRUE(fll->isReady(&why)) << s.name << ": " << why;
      EXPECT_LT(worst_difference(*fis, s, true), 1e-12) << s.name << " (.fis)";
      EXPECT_LT(worst_difference(*fll, s, false), 1e-12) << s.name << " (.fll locks its inputs to the range)";
    }
  }
}

TEST(FuzzyExport, LearnedTablesAreNotTheFixedOnes) {
  // the SOFC's exported tables are its learned ones (a check that the test above compares something)
  const auto sofc = systems_of("sofc"), flc = systems_of("flc");
  EXPECT_NE(sofc[0].table, flc[0].table);
  EXPECT_EQ(flc[0].table, control::state_evaluation_table(flc[0].universe_limit));
}

TEST(FuzzyExport, MissingLearnedTableNamesTheSection) {
  const auto cfg = experiment::load_case(kSource / "experiments" / "case2.yaml");
  EXPECT_THROW(
      {
        try {
          exporting::controller_fuzzy_systems(cfg.find("sofc")->config, "sofc", "armbench-control-learned-state-v1\n");
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("rule_table_J1"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

matvar_t* field(matvar_t* s, const char* name) {
  matvar_t* f = Mat_VarGetStructFieldByName(s, name, 0);
  EXPECT_NE(f, nullptr) << name;
  return f;
}

TEST(MatExport, ReadsBackToTheRunsNumbers) {
  const fs::path out = fs::path(testing::TempDir()) / "armbench_export_mat";
  fs::remove_all(out);
  const auto r = exporting::export_run({kSource / "results" / "case2", kSource / "experiments" / "case2.yaml", out});
  ASSERT_TRUE(fs::exists(out / "results.mat"));
  EXPECT_TRUE(fs::exists(out / "sofc_J3.fis") && fs::exists(out / "sfrbfnc_J5.fll") && !fs::exists(out / "pid_J1.fis"));
  mat_t* mat = Mat_Open((out / "results.mat").c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  matvar_t* metrics = Mat_VarRead(mat, "metrics");
  ASSERT_NE(metrics, nullptr);
  matvar_t* rms = field(metrics, "rms_error");
  const double* v = static_cast<const double*>(rms->data);
  // the second data row of results/case2/metrics.csv: flc J2
  std::istringstream csv(read(kSource / "results" / "case2" / "metrics.csv"));
  std::string line;
  std::getline(csv, line);
  std::getline(csv, line);
  std::getline(csv, line);
  std::vector<std::string> cells;
  std::stringstream row(line);
  for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
  ASSERT_EQ(cells.size(), 10u);
  const double expected = std::stod(cells[7]);  // rms_error (experiment/results_format.hpp)
  EXPECT_DOUBLE_EQ(v[1], expected) << line;
  matvar_t* tables = Mat_VarRead(mat, "rule_tables");
  matvar_t* sofc = field(tables, "sofc");
  ASSERT_EQ(sofc->rank, 3);
  EXPECT_EQ(sofc->dims[0], 7u);
  EXPECT_EQ(sofc->dims[2], 5u);
  const auto systems = systems_of("sofc");
  const double* t = static_cast<const double*>(sofc->data);
  EXPECT_EQ(t[2 + 7 * 4 + 49 * 1], systems[1].table[2][4]);  // J2, error label NS, error-change PS
  matvar_t* learned = Mat_VarRead(mat, "learned");
  matvar_t* text = field(learned, "sofc");
  EXPECT_EQ(std::string(static_cast<const char*>(text->data), text->nbytes),
            read(kSource / "results" / "case2" / "learned_sofc.txt"));
  Mat_VarFree(metrics);
  Mat_VarFree(tables);
  Mat_VarFree(learned);
  Mat_Close(mat);
  EXPECT_EQ(r.files.front(), "results.mat");
}

TEST(MatExport, OutPolicyRefusesWithoutForce) {
  const fs::path out = fs::path(testing::TempDir()) / "armbench_export_policy";
  fs::remove_all(out);
  const exporting::ExportOptions o{kSource / "results" / "case2", kSource / "experiments" / "case2.yaml", out};
  exporting::export_run(o);
  EXPECT_THROW(exporting::export_run(o), experiment::OutputRefused);
  exporting::ExportOptions forced = o;
  forced.force = true;
  EXPECT_NO_THROW(exporting::export_run(forced));
  const fs::path mine = fs::path(testing::TempDir()) / "armbench_export_mine";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "mine";
  forced.out = mine;
  EXPECT_THROW(exporting::export_run(forced), experiment::OutputRefused);
  EXPECT_EQ(read(mine / "notes.txt"), "mine");
}

// A run made with --set (its manifest lists "overrides") is exported with the same --set, which
// reaches the exported laws; without them, or with others, the export is refused and writes nothing.
TEST(MatExport, OverridesMustBeTheRunsOwn) {
  const fs::path run = fs::path(testing::TempDir()) / "armbench_export_set_run";
  fs::remove_all(run);
  fs::copy(kSource / "results" / "case2", run, fs::copy_options::recursive);
  const std::string set = "controllers.sofc.flc.beta_error=[2, 2, 2, 2, 2]";
  std::string manifest = read(run / "manifest.json");
  manifest.replace(manifest.find("\"argv\""), 0, "\"overrides\": [\"" + set + "\"],\n  ");
  std::ofstream(run / "manifest.json") << manifest;
  const fs::path out = fs::path(testing::TempDir()) / "armbench_export_set_out";
  fs::remove_all(out);
  exporting::ExportOptions o{run, kSource / "experiments" / "case2.yaml", out};
  try {
    exporting::export_run(o);
    ADD_FAILURE() << "exported a --set run without its overrides";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "overrides") << e.what();
    EXPECT_NE(std::string(e.what()).find("--set " + set), std::string::npos) << e.what();
  }
  o.overrides = experiment::parse_overrides({"controllers.sofc.flc.beta_error=[3, 3, 3, 3, 3]"});
  EXPECT_THROW(exporting::export_run(o), ConfigError);
  EXPECT_FALSE(fs::exists(out)) << "nothing written";
  o.overrides = experiment::parse_overrides({set});
  exporting::export_run(o);
  EXPECT_NE(read(out / "manifest.json").find(set), std::string::npos);
  EXPECT_NE(read(out / "sofc_J3.fll").find("beta1 = 2,"), std::string::npos) << read(out / "sofc_J3.fll");
}

}  // namespace
