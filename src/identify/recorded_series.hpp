#pragma once
// Recorded time series (the timeseries_<controller>_c<cycle>.csv of `armbench run` and of
// `armbench-rt`, experiment/timeseries_csv.hpp) and the channels a target can fit.
//
// Inputs : the CSV file (header t, J<i>_ref, J<i>_meas, J<i>_err, J<i>_u, ..., optionally X_...).
// Outputs: RecordedSeries (t and every column by name); Channel parsed from a column name
//          ("J3_meas", "X_err", or "J3" for a metric); channel_value() reads the same quantity
//          from a simulated CycleRecord. Errors: ConfigError naming the file, line and column.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiment/cycle_record.hpp"

namespace armbench::identify {

enum class Quantity { Reference, Measured, Error, Command, Fuzzy, Network };

struct Channel {
  std::string name;       ///< as written: "J3_meas", "J3"
  bool tool = false;      ///< X/Y/Z of the tool point (Cartesian cases), else a joint
  std::size_t index = 0;  ///< joint 0..5 or axis 0..2
  Quantity quantity = Quantity::Error;
};

/// "J3_meas" -> joint 2 Measured; "X_err" -> tool 0 Error; nullopt when not a channel name.
/// With metric = true: "J3" / "X" (the metrics.csv channel names), quantity Error.
std::optional<Channel> parse_channel(const std::string& name, bool metric);

struct RecordedSeries {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> columns;
};

/// The largest recorded time series read (a 60 s cycle at 200 Hz is about 2 MB): a regular file
/// only, so /dev/zero or a FIFO named as a target is refused instead of read forever.
inline constexpr std::uintmax_t kMaxRecordedSeriesBytes = 512u << 20;

RecordedSeries read_recorded_series(const std::filesystem::path& file);

/// The channel's value at sample k of a simulated cycle (errors: reference - measured).
double channel_value(const experiment::CycleRecord& rec, const Channel& c, std::size_t k);

}  // namespace armbench::identify
