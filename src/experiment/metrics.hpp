#pragma once
// Tracking metrics of one cycle, in the metrics.csv schema shared by the simulator runner and the
// hardware target (kMetricsHeader, results_format.hpp):
//   case,controller,cycle,reported,channel,error_unit,max_abs_error,rms_error,control_tv_V,control_max_abs_V
//
// Inputs : a CycleRecord (controller units, volts).
// Outputs: one MetricsRow per channel: J1..J6 always, X/Y/Z (tool point, mm) for Cartesian cases.
//   max_abs_error   = max_k |e(k)|,  e(k) = reference(k) - measured(k)
//   rms_error       = sqrt(1/K sum_k e(k)^2) over all K samples of the cycle
//   control_tv      = sum_{k>=1} |u(k) - u(k-1)|  (total variation of the command, V; empty for X/Y/Z)
//   control_max_abs = max_k |u(k)|                (V; empty for X/Y/Z)
//   reported        = true on the rows of the cycle the paper reports (the controller's `cycles`
//                     in the case file: Case 1 SOFC 5, SFRBFNC 2; set by the runner, false here)
// Numbers are printed with a fixed format ("%.6f") so the same run gives a byte-identical file.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/cycle_record.hpp"
#include "experiment/results_format.hpp"  // kMetricsHeader

namespace armbench::experiment {

struct MetricsRow {
  std::string case_name, controller;
  int cycle = 1;
  std::string channel, unit;
  double max_abs_error = 0.0, rms_error = 0.0;
  std::optional<double> control_tv, control_max_abs;
  bool reported = false;  ///< the cycle the paper's comparison uses (written after `cycle`)
};

std::vector<MetricsRow> compute_metrics(const std::string& case_name, const CycleRecord& record);

/// One CSV line (no newline) in the fixed format.
std::string format_metrics_row(const MetricsRow& row);
void write_metrics_csv(const std::filesystem::path& file, const std::vector<MetricsRow>& rows);
/// Reads a metrics.csv written by write_metrics_csv; a malformed file is a ConfigError.
std::vector<MetricsRow> read_metrics_csv(const std::filesystem::path& file);

/// The row for (controller, cycle, channel), or nullptr.
const MetricsRow* find_metric(const std::vector<MetricsRow>& rows, const std::string& controller, int cycle,
                              const std::string& channel);

}  // namespace armbench::experiment
