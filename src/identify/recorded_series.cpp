// Reading recorded time series and naming channels (see recorded_series.hpp).
#include "identify/recorded_series.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/config_error.hpp"
#include "common/csv_fields.hpp"
#include "common/input_file.hpp"

namespace armbench::identify {
namespace {

constexpr std::pair<const char*, Quantity> kSuffixes[] = {{"_ref", Quantity::Reference}, {"_meas", Quantity::Measured},
                                                          {"_err", Quantity::Error},     {"_u", Quantity::Command},
                                                          {"_u_fuzzy", Quantity::Fuzzy}, {"_u_net", Quantity::Network}};

// The stem "J3" / "X": joint 0..5 or tool axis 0..2.
std::optional<std::pair<bool, std::size_t>> parse_stem(const std::string& stem) {
  if (stem.size() == 2 && stem[0] == 'J' && stem[1] >= '1' && stem[1] <= '6')
    return std::pair{false, static_cast<std::size_t>(stem[1] - '1')};
  if (stem.size() == 1 && stem[0] >= 'X' && stem[0] <= 'Z')
    return std::pair{true, static_cast<std::size_t>(stem[0] - 'X')};
  return std::nullopt;
}

// A column of a run's time series carries its unit ("J3_meas_deg", "J2_u_V", "X_err_mm",
// experiment/results_format.hpp); the channel a spec names is the column without it ("J3_meas").
// Recordings written before the units were added ("J3_meas") read unchanged.
std::string channel_key(const std::string& column) {
  for (const char* unit : {"_mm", "_deg", "_V"}) {
    const std::string u(unit);
    if (column.size() > u.size() && column.compare(column.size() - u.size(), u.size(), u) == 0)
      return column.substr(0, column.size() - u.size());
  }
  return column;
}

// The first column is the time: t_s (results_format.hpp), or t in older recordings.
void check_time_column(const std::filesystem::path& file, const std::vector<std::string>& header) {
  if (header.empty() || (header[0] != "t_s" && header[0] != "t"))
    throw ConfigError(file.string(), 1, "t_s", header.empty() ? "" : header[0],
                      "the first column must be the time t_s");
}

}  // namespace

std::optional<Channel> parse_channel(const std::string& name, bool metric) {
  if (metric) {
    const auto stem = parse_stem(name);
    if (!stem) return std::nullopt;
    return Channel{name, stem->first, stem->second, Quantity::Error};
  }
  const auto us = name.find('_');
  if (us == std::string::npos) return std::nullopt;
  const auto stem = parse_stem(name.substr(0, us));
  if (!stem) return std::nullopt;
  for (const auto& [suffix, q] : kSuffixes) {
    if (name.substr(us) != suffix) continue;
    const bool joint_only = q == Quantity::Command || q == Quantity::Fuzzy || q == Quantity::Network;
    if (stem->first && joint_only) return std::nullopt;
    return Channel{name, stem->first, stem->second, q};
  }
  return std::nullopt;
}

RecordedSeries read_recorded_series(const std::filesystem::path& file) {
  std::istringstream in(read_input_file(file.string(), kMaxRecordedSeriesBytes));  // regular files only
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(file.string(), 1, "", "", "empty file (expected a header)");
  const std::vector<std::string> header = split_csv_fields(line);
  check_time_column(file, header);
  RecordedSeries out;
  std::vector<std::vector<double>> cols(header.size());
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_fields(line);
    if (cells.size() != header.size())
      throw ConfigError(file.string(), line_no, "", std::to_string(cells.size()),
                        "expected " + std::to_string(header.size()) + " columns");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      const auto r = std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), v);
      if (r.ec != std::errc{} || r.ptr != cells[c].data() + cells[c].size() || !std::isfinite(v))
        throw ConfigError(file.string(), line_no, header[c], cells[c], "expected a finite number");
      cols[c].push_back(v);
    }
  }
  if (cols[0].empty()) throw ConfigError(file.string(), 2, header[0], "", "no samples");
  out.t = std::move(cols[0]);
  for (std::size_t c = 1; c < header.size(); ++c) out.columns[channel_key(header[c])] = std::move(cols[c]);
  return out;
}

double channel_value(const experiment::CycleRecord& rec, const Channel& c, std::size_t k) {
  if (c.tool) {
    const double r = rec.tool_reference[k][c.index], m = rec.tool_measured[k][c.index];
    return c.quantity == Quantity::Reference ? r : c.quantity == Quantity::Measured ? m : r - m;
  }
  const std::size_t j = c.index;
  switch (c.quantity) {
    case Quantity::Reference:
      return rec.reference[k][j];
    case Quantity::Measured:
      return rec.measured[k][j];
    case Quantity::Error:
      return rec.reference[k][j] - rec.measured[k][j];
    case Quantity::Command:
      return rec.command[k][j];
    case Quantity::Fuzzy:
      return rec.fuzzy[k][j];
    case Quantity::Network:
      return rec.network[k][j];
  }
  return 0.0;
}

}  // namespace armbench::identify
