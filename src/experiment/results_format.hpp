#pragma once
// The results directory's format in one place: every file name and every CSV column name that a
// writer (the simulator runner, armbench-rt, armbench reproduce) or a reader (the renderer, the
// paper comparison, the HIL test) uses. scripts/plot and docs spell the same names; change them
// here first.
//
// Inputs : a controller name and a learning-cycle index where a name depends on them.
// Outputs: file names (relative to a case's run directory or to the results directory) and the
//          column headers of metrics.csv and timeseries_<controller>_c<cycle>.csv.
// Depends on nothing but the joint labels and units, so every layer that reads or writes results links it.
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

// ---- an identification (armbench identify; the files its --out policy recognises) ----
inline constexpr std::string_view kIdentifyReportFileName = "report.md";
inline constexpr std::string_view kIdentifyParametersFileName = "parameters.csv";
inline constexpr std::string_view kIdentifyHistoryFileName = "history.csv";
inline constexpr std::string_view kIdentifyFitFileName = "fit.csv";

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

// Every quantity carries its unit in its column name ("quantity_unit"), or, where the unit varies
// by row, in a unit column of that row; results/DATA.md gives every column's type, unit and meaning.

// ---- metrics.csv ----
/// One row per case x controller x cycle x channel. `reported` is true on the rows the paper's
/// comparison uses (the controller's `cycles`: Case 1 SOFC 5, SFRBFNC 2; otherwise 1);
/// `error_unit` (mm or deg) is the unit of max_abs_error and rms_error on that row.
inline constexpr const char* kMetricsHeader =
    "case,controller,cycle,reported,channel,error_unit,max_abs_error,rms_error,control_tv_V,control_max_abs_V";
inline constexpr std::size_t kMetricsColumns = 10;

// ---- claims.csv ----
/// One row per claim of the paper: both numbers in `unit`, the cycle each belongs to, and `holds`
/// (true / false; empty when the claim could not be evaluated).
inline constexpr const char* kClaimsHeader =
    "claim,case,channel,metric,statement,unit,sofc,sfrbfnc,sofc_cycle,sfrbfnc_cycle,holds";

// ---- paper_comparison.csv (armbench reproduce): paper and ours in `unit`, ratio = ours / paper ----
inline constexpr const char* kPaperComparisonHeader = "case,channel,unit,controller,metric,paper,ours,ratio";

// ---- armbench-rt: timing.csv, timing_cycles.csv ----
inline constexpr const char* kTimingHeader = "quantity,unit,samples,mean,std,min,max,p99,overruns";
inline constexpr const char* kTimingCyclesHeader = "cycle,t_wake_s,period_us,wake_latency_us,execution_us,overrun";

// ---- timeseries_<controller>_c<cycle>.csv ----
inline constexpr std::string_view kTimeColumn = "t_s";
/// Per joint J<i>: reference, measured, error (in the joint's unit: mm for J1, deg for J2..J6),
/// then the command and its fuzzy / network parts (V), in this order.
inline constexpr std::array<std::string_view, 6> kJointQuantities = {"ref", "meas", "err", "u", "u_fuzzy", "u_net"};
inline constexpr std::string_view kReference = "ref";
inline constexpr std::string_view kMeasured = "meas";
/// Cartesian cases: the tool point's X/Y/Z reference, measured and error (mm).
inline constexpr std::array<std::string_view, 3> kToolAxes = {"X", "Y", "Z"};
inline constexpr std::array<std::string_view, 3> kToolQuantities = {"ref", "meas", "err"};

/// "J1_ref_mm", "J3_err_deg", "J2_u_V": a quantity of kJointQuantities of joint `joint` (0-based).
std::string joint_column(std::size_t joint, std::string_view quantity);
/// "X_meas_mm": a quantity of kToolQuantities of a tool axis.
std::string tool_column(std::string_view axis, std::string_view quantity);
/// The time-series header (no newline): t_s, the joints' columns, the tool's when `cartesian`.
std::string timeseries_header(bool cartesian);

}  // namespace armbench::experiment
