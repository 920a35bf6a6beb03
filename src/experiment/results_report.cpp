#include "experiment/results_report.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "common/config_error.hpp"
#include "experiment/results_format.hpp"
#include "experiment/staging_dir.hpp"

namespace armbench::experiment {

namespace {
constexpr const char* kBegin = "<!-- BEGIN armbench reproduce -->";
constexpr const char* kEnd = "<!-- END armbench reproduce -->";
}  // namespace

CaseRun read_case_run(const std::filesystem::path& dir) {
  CaseRun run;
  run.rows = read_metrics_csv(dir / kMetricsFileName);
  const std::filesystem::path manifest = dir / kManifestFileName;
  std::ifstream in(manifest);
  if (!in) throw ConfigError(manifest.string(), 0, "", "", "no such file");
  nlohmann::json j;
  try {
    in >> j;
    run.case_name = j.at("case").get<std::string>();
    for (const auto& [k, v] : j.at("reported_cycles").items()) run.reported_cycles[k] = v.get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(manifest.string(), 0, "", "", std::string("malformed manifest: ") + e.what());
  }
  return run;
}

std::string splice_generated_section(const std::string& existing, const std::string& generated) {
  const std::string block = std::string(kBegin) + "\n" + generated + kEnd + "\n";
  const auto b = existing.find(kBegin);
  const auto e = existing.find(kEnd);
  if (b == std::string::npos || e == std::string::npos || e < b) {
    return existing + (existing.empty() || existing.back() == '\n' ? "" : "\n") + (existing.empty() ? "" : "\n") +
           block;
  }
  std::size_t after = e + std::string(kEnd).size();
  if (after < existing.size() && existing[after] == '\n') ++after;
  return existing.substr(0, b) + block + existing.substr(after);
}

ReportSummary write_results_report(const std::filesystem::path& results_dir, const std::vector<CaseRun>& runs,
                                   const std::string& extra_markdown) {
  ReportSummary s;
  s.comparison = compare_with_paper(runs);
  s.claims = evaluate_claims(runs);
  write_file_atomically(results_dir / kPaperComparisonFileName, comparison_csv(s.comparison));
  write_file_atomically(results_dir / kClaimsFileName, claims_csv(s.claims));
  std::string existing;
  {
    std::ifstream in(results_dir / kResultsReadmeFileName);
    if (in) {
      std::stringstream ss;
      ss << in.rdbuf();
      existing = ss.str();
    }
  }
  if (existing.empty()) existing = "# Results\n";
  const std::string generated = extra_markdown + "\n" + comparison_markdown(runs, s.comparison, s.claims);
  write_file_atomically(results_dir / kResultsReadmeFileName, splice_generated_section(existing, generated));
  return s;
}

}  // namespace armbench::experiment
