#pragma once
// The top-level reproduction report: results/paper_comparison.csv, results/claims.csv and the
// generated section of results/README.md.
//
// Inputs : the case run directories (metrics.csv + manifest.json's reported_cycles).
// Outputs: files written atomically. README.md keeps everything outside the markers
//          <!-- BEGIN armbench reproduce --> ... <!-- END armbench reproduce -->, so text and figures
//          others add to results/README.md survive a re-run.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/paper_comparison.hpp"

namespace armbench::experiment {

/// Reads <dir>/metrics.csv and <dir>/manifest.json (case name, reported cycles).
CaseRun read_case_run(const std::filesystem::path& dir);

struct ReportSummary {
  std::vector<ComparisonRow> comparison;
  std::vector<ClaimResult> claims;
};

/// `extra_markdown` goes into the generated section (e.g. wall time, command line).
ReportSummary write_results_report(const std::filesystem::path& results_dir, const std::vector<CaseRun>& runs,
                                   const std::string& extra_markdown);

/// Replaces the marked section of `existing` (or appends it) with `generated`.
std::string splice_generated_section(const std::string& existing, const std::string& generated);

}  // namespace armbench::experiment
