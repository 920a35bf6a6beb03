#pragma once
// The CI gate: per case, controller and channel, bounds on max and RMS tracking error.
//
// Input : experiments/thresholds.yaml (strict):
//   margin: 1.5          # bounds = margin x the value of an honest run (documentation + generator)
//   floor: 0.001         # smallest bound, mm or deg (an error of 0 must not give a bound of 0)
//   cases:
//     case1:
//       sofc: {cycle: 5, channels: {J1: {max: 0.1, rms: 0.02}, ...}}
//   and the metrics.csv rows of a run. Unknown controllers (not a controller kind), channels (not
//   J1..J6, X, Y, Z) and cycles outside 1..1000 are ConfigErrors naming file, line and field.
// Output: one ThresholdCheck per bound (value, bound, pass), a printable table, and
//         make_thresholds_yaml() which writes the file from an honest run.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "experiment/metrics.hpp"

namespace armbench::experiment {

struct ThresholdEntry {
  std::string case_name, controller, channel;
  int cycle = 1;
  double max_bound = 0.0, rms_bound = 0.0;
};

inline constexpr std::size_t kMaxCaseNameLength = 64;

struct Thresholds {
  std::string file;  ///< where it was read from, for errors
  double margin = 1.5;
  double floor = 1e-3;
  std::vector<ThresholdEntry> entries;
};

Thresholds load_thresholds(const std::filesystem::path& yaml);

struct ThresholdCheck {
  ThresholdEntry entry;
  bool found = false;  ///< the run has a row for this bound (a missing row fails)
  double max_value = 0.0, rms_value = 0.0;
  bool pass() const { return found && max_value <= entry.max_bound && rms_value <= entry.rms_bound; }
};

/// Checks every bound of `case_name` against `rows` (the case's metrics.csv).
std::vector<ThresholdCheck> check_thresholds(const Thresholds& t, const std::string& case_name,
                                             const std::vector<MetricsRow>& rows);
/// Table "case controller cycle channel  max / bound  rms / bound  PASS|FAIL".
std::string format_threshold_table(const std::vector<ThresholdCheck>& checks);

struct CaseMetrics {
  std::string case_name;
  std::vector<MetricsRow> rows;
  std::map<std::string, int> reported_cycles;  ///< controller -> gated cycle
};
/// thresholds.yaml text: bound = max(margin * value, floor) for J1..J6 (and X/Y/Z when present).
std::string make_thresholds_yaml(const std::vector<CaseMetrics>& cases, double margin, double floor);

}  // namespace armbench::experiment
