#pragma once
// `armbench reproduce`: the paper's Cases 1-3 in order, Cases 2 and 3 starting from the state
// Case 1 learned, then the paper comparison and the claims.
//
// Inputs : ReproduceOptions (the experiments directory holding case1.yaml, case2.yaml, case3.yaml;
//          the results directory; parallelism; progress).
// Work   : every case file and what it names (models, reference, controllers) is read and checked
//          before the first simulation step.
// Outputs: <out>/case1, case2, case3 (each as run_case writes it), <out>/paper_comparison.csv,
//          <out>/claims.csv, the generated section of <out>/README.md, <out>/manifest.json
//          ("armbench_output": "reproduce"). The whole tree is built in a staging directory
//          beside <out> (staging_dir.hpp) and published with one rename, after `before_publish`
//          (the renderings) ran on it: a failure or a kill at any point leaves the previous <out>
//          as it was. Other entries of a previous <out> (figures, hand-written README text
//          outside the generated section) are carried into the new tree as hard links.
// The --out policy (output_policy.hpp) is the caller's: this replaces whatever <out> holds.
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "experiment/case_runner.hpp"
#include "experiment/results_report.hpp"

namespace armbench::experiment {

struct ReproduceOptions {
  std::filesystem::path experiments_dir;
  std::filesystem::path out;
  std::optional<std::filesystem::path> actuators;  ///< drive-train model for every case (default: the cases')
  Overrides overrides;                             ///< --set edits applied to every case (overrides.hpp)
  bool quiet = false;
  int jobs = 2;
  std::vector<std::string> argv;  ///< the program's argv as given, for the manifests
};

struct ReproduceResult {
  std::vector<CaseResult> cases;
  ReportSummary report;
  double wall_time_s = 0.0;
  double simulated_time_s = 0.0;
};

inline constexpr const char* kPaperCases[] = {"case1", "case2", "case3"};

/// Runs with `staged.cases[i].dir` inside the staging tree, before it is published.
using BeforePublish = std::function<void(const ReproduceResult& staged)>;

ReproduceResult run_reproduction(const ReproduceOptions& options, const BeforePublish& before_publish = {});

}  // namespace armbench::experiment
