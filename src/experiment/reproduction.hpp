#pragma once
// `armbench reproduce`: the paper's Cases 1-3 in order, Cases 2 and 3 starting from the state
// Case 1 learned, then the paper comparison and the claims.
//
// Inputs : ReproduceOptions (the experiments directory holding case1.yaml, case2.yaml, case3.yaml;
//          the results directory; parallelism; progress).
// Outputs: <out>/case1, case2, case3 (each as run_case writes it), <out>/paper_comparison.csv,
//          <out>/claims.csv, the generated section of <out>/README.md. Each case directory is
//          replaced atomically; files others put in <out> (figures, stills) are left alone.
#include <filesystem>
#include <optional>
#include <vector>

#include "experiment/case_runner.hpp"
#include "experiment/results_report.hpp"

namespace armbench::experiment {

struct ReproduceOptions {
  std::filesystem::path experiments_dir;
  std::filesystem::path out;
  std::optional<std::filesystem::path> actuators;  ///< drive-train model for every case (default: the cases')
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

ReproduceResult run_reproduction(const ReproduceOptions& options);

}  // namespace armbench::experiment
