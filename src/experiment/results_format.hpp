#pragma once
// The results directory's format in one place: every file name and every CSV column name that a
// writer (the simulator runner, armbench-rt, armbench reproduce) or a reader (the renderer, the
// paper comparison, the HIL test) uses. scripts/plot and docs spell the same names; change them
// here first.
//
// Inputs : a controller name and a learning-cycle index where a name depends on them.
// Outputs: file names (relative to a case's run directory or to the results directory) and the
//          column headers of metrics.csv and timeseries_<controller>_c<cycle>.csv.
// Depends on nothing but the joint labels, so every layer that reads or writes results links it.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace armbench::experiment {

// ---- one case's run directory ----
inline constexpr std::string_view kMetricsFileName = "metrics.csv";
inline constexpr std::string_view kManifestFileName = "manifest.json";
/// armbench-rt only: the loop's timing summary, every cycle's timing, the run's outcome.
inline constexpr std::string_view kTimingFileName = "timing.csv";
inline constexpr std::string_view kTimingCyclesFileName = "timing_cycles.csv";
inline constexpr std::string_view kRunSummaryFileName = "run.txt";

// ---- the results directory (armbench reproduce) ----
inline constexpr std::string_view kPaperComparisonFileName = "paper_comparison.csv";
inline constexpr std::string_view kClaimsFileName = "claims.csv";
inline constexpr std::string_view kResultsReadmeFileName = "README.md";

// ---- the readings comparison (armbench readings, results/readings/) ----
inline constexpr std::string_view kReadingsCsvFileName = "readings.csv";
inline constexpr std::string_view kReadingsMarkdownFileName = "readings.md";
/// network_<reading>_<candidate>.csv: the traced candidates' network per sample (scripts/plot_readings).
inline constexpr std::string_view kReadingsTracePrefix = "network_";

/// learned_<controller>.txt: the learned state after the reported cycle (what later cases load).
std::string learned_state_file_name(const std::string& controller);
/// learned_<controller>_final.txt: after the last cycle of a long run.
std::string final_learned_state_file_name(const std::string& controller);
/// timeseries_<controller>_c<cycle>.csv
std::string timeseries_file_name(const std::string& controller, int cycle);
/// The prefix every time-series file starts with ("timeseries_").
inline constexpr std::string_view kTimeseriesPrefix = "timeseries_";
/// The cycle of `file_name` when it is a time series of `controller`, else nullopt.
std::optional<int> timeseries_cycle(const std::string& file_name, const std::string& controller);

// ---- metrics.csv ----
inline constexpr const char* kMetricsHeader =
    "case,controller,cycle,channel,unit,max_abs_error,rms_error,control_tv,control_max_abs";
inline constexpr std::size_t kMetricsColumns = 9;

// ---- paper_comparison.csv, claims.csv (armbench reproduce) ----
inline constexpr const char* kPaperComparisonHeader = "case,channel,unit,controller,metric,paper,ours,ratio";
inline constexpr const char* kClaimsHeader = "claim,statement,result,numbers";

// ---- armbench-rt: timing.csv, timing_cycles.csv ----
inline constexpr const char* kTimingHeader = "quantity,unit,samples,mean,std,min,max,p99,overruns";
inline constexpr const char* kTimingCyclesHeader = "cycle,t_wake_s,period_us,wake_latency_us,execution_us,overrun";

// ---- timeseries_<controller>_c<cycle>.csv ----
inline constexpr std::string_view kTimeColumn = "t";
/// Per joint J<i>: reference, measured, error (mm or deg), command and its fuzzy / network parts (V).
inline constexpr std::array<std::string_view, 6> kJointColumnSuffixes = {"_ref", "_meas", "_err",
                                                                         "_u",   "_u_fuzzy", "_u_net"};
inline constexpr std::string_view kReferenceSuffix = "_ref";
inline constexpr std::string_view kMeasuredSuffix = "_meas";
/// Cartesian cases: the tool point's X/Y/Z reference, measured and error (mm).
inline constexpr std::array<std::string_view, 3> kToolAxes = {"X", "Y", "Z"};
inline constexpr std::array<std::string_view, 3> kToolColumnSuffixes = {"_ref", "_meas", "_err"};

/// "<label><suffix>", e.g. column_name("J1", kMeasuredSuffix) == "J1_meas".
std::string column_name(std::string_view label, std::string_view suffix);
/// The time-series header (no newline): t, the joints' columns, the tool's when `cartesian`.
std::string timeseries_header(bool cartesian);

}  // namespace armbench::experiment
