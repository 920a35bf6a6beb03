#pragma once
// The sweep's tidy table (table.csv): one row per point x case x controller x cycle x channel.
//   point,<axis columns...>,case,controller,cycle,reported,channel,error_unit,max_abs_error,
//   rms_error,control_tv_V,control_max_abs_V,class,error_swing_Hz,command_swing_Hz,status,error
// The columns from `case` to `control_max_abs_V` are metrics.csv's (experiment/metrics.hpp, same
// fixed formats); the axis columns hold the point's values as --set takes them; class is
// classification.hpp's (tracks / oscillates / unstable) with the two swing rates it compares with
// kOscillationHz (Hz, "%.3f"; command_swing_Hz empty for X/Y/Z); status is ok, diverged (the simulation left
// every physical range: class unstable, metrics empty, the cycle it diverged in) or failed (an
// error: class and metrics empty); error is the message (RFC 4180 quoted when needed).
// The table is the point files (points/pNNNNNN.csv) concatenated in point order under the header,
// so it is byte-identical however the points were scheduled, threaded or sharded.
#include <string>
#include <string_view>
#include <vector>

namespace armbench::sweep {

inline constexpr const char* kTableFileName = "table.csv";
inline constexpr const char* kPointsDirName = "points";

/// RFC 4180: as is, or in double quotes (quotes doubled) when it holds a comma, quote or newline.
std::string csv_field(std::string_view s);
std::string table_header(const std::vector<std::string>& axis_columns);
/// One row: `metrics` is format_metrics_row's text (or the same columns for a row without numbers).
/// `swings`: "f_e,f_u" (classification.hpp, "%.3f"; f_u empty for X/Y/Z), or "," without numbers.
std::string table_row(std::size_t point, const std::vector<std::string>& values, const std::string& metrics,
                      std::string_view behaviour, std::string_view swings, std::string_view status,
                      std::string_view error);
/// "p000042": the point files' stem.
std::string point_stem(std::size_t point);

}  // namespace armbench::sweep
