// The tidy table's text (see sweep_table.hpp).
#include "sweep/sweep_table.hpp"

#include <cstdio>

#include "experiment/results_format.hpp"

namespace armbench::sweep {

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    out.push_back(c);
    if (c == '"') out.push_back('"');  // doubled
  }
  out.push_back('"');
  return out;
}

std::string table_header(const std::vector<std::string>& axis_columns) {
  std::string s = "point";
  for (const std::string& c : axis_columns) s.append(",").append(csv_field(c));
  return s.append(",")
      .append(experiment::kMetricsHeader)
      .append(",class,error_swing_Hz,command_swing_Hz,status,error\n");
}

std::string table_row(std::size_t point, const std::vector<std::string>& values, const std::string& metrics,
                      std::string_view behaviour, std::string_view swings, std::string_view status,
                      std::string_view error) {
  std::string s = std::to_string(point);
  for (const std::string& v : values) s.append(",").append(csv_field(v));
  s.append(",").append(metrics).append(",").append(behaviour).append(",").append(swings).append(",");
  s.append(status).append(",");
  return s.append(csv_field(error)).append("\n");
}

std::string point_stem(std::size_t point) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "p%06zu", point);
  return buf;
}

}  // namespace armbench::sweep
