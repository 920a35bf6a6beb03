#include "experiment/metrics.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/config_error.hpp"
#include "common/csv_fields.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace armbench::experiment {

namespace {

struct ErrorStats {
  double max_abs = 0.0, sum_sq = 0.0;
  void add(double e) {
    max_abs = std::max(max_abs, std::abs(e));
    sum_sq += e * e;
  }
  double rms(std::size_t n) const { return n == 0 ? 0.0 : std::sqrt(sum_sq / static_cast<double>(n)); }
};

std::string fixed(double v) { return fixed6(v); }  // checked, never truncated (common/number_format.hpp)

}  // namespace

std::vector<MetricsRow> compute_metrics(const std::string& case_name, const CycleRecord& r) {
  std::vector<MetricsRow> rows;
  const std::size_t n = r.size();
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    ErrorStats err;
    double tv = 0.0, umax = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      err.add(r.reference[k][j] - r.measured[k][j]);
      umax = std::max(umax, std::abs(r.command[k][j]));
      if (k > 0) tv += std::abs(r.command[k][j] - r.command[k - 1][j]);
    }
    MetricsRow row{case_name,
                   r.controller,
                   r.cycle,
                   std::string(kJointLabels[j]),
                   std::string(units::controller_unit_name(kJointKinds[j])),
                   err.max_abs,
                   err.rms(n),
                   tv,
                   umax};
    rows.push_back(row);
  }
  if (r.cartesian) {
    static constexpr const char* kAxes[3] = {"X", "Y", "Z"};
    for (std::size_t a = 0; a < 3; ++a) {
      ErrorStats err;
      for (std::size_t k = 0; k < n; ++k) err.add(r.tool_reference[k][a] - r.tool_measured[k][a]);
      rows.push_back(
          {case_name, r.controller, r.cycle, kAxes[a], "mm", err.max_abs, err.rms(n), std::nullopt, std::nullopt});
    }
  }
  return rows;
}

std::string format_metrics_row(const MetricsRow& r) {
  std::string s = r.case_name + "," + r.controller + "," + std::to_string(r.cycle) + "," +
                  (r.reported ? "true" : "false") + "," + r.channel + "," + r.unit + "," + fixed(r.max_abs_error) +
                  "," + fixed(r.rms_error) + ",";
  if (r.control_tv) s += fixed(*r.control_tv);
  s += ",";
  if (r.control_max_abs) s += fixed(*r.control_max_abs);
  return s;
}

void write_metrics_csv(const std::filesystem::path& file, const std::vector<MetricsRow>& rows) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << kMetricsHeader << "\n";
  for (const MetricsRow& r : rows) out << format_metrics_row(r) << "\n";
  out.close();
  if (!out) throw std::runtime_error("error writing " + file.string() + " (disk full?)");
}

std::vector<MetricsRow> read_metrics_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string(), 0, "", "", "no such file");
  std::string line;
  std::getline(in, line);
  if (line != kMetricsHeader) throw ConfigError(file.string(), 1, "", line, "not a metrics.csv header");
  std::vector<MetricsRow> rows;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::vector<std::string> c = split_csv_fields(line);
    if (c.size() != kMetricsColumns)
      throw ConfigError(file.string(), lineno, "", line, "expected " + std::to_string(kMetricsColumns) + " columns");
    if (c[3] != "true" && c[3] != "false")
      throw ConfigError(file.string(), lineno, "reported", c[3], "expected true or false");
    try {
      MetricsRow r;
      r.case_name = c[0];
      r.controller = c[1];
      r.cycle = std::stoi(c[2]);
      r.reported = c[3] == "true";
      r.channel = c[4];
      r.unit = c[5];
      r.max_abs_error = std::stod(c[6]);
      r.rms_error = std::stod(c[7]);
      if (!c[8].empty()) r.control_tv = std::stod(c[8]);
      if (!c[9].empty()) r.control_max_abs = std::stod(c[9]);
      rows.push_back(r);
    } catch (const std::logic_error&) {
      throw ConfigError(file.string(), lineno, "", line, "malformed number");
    }
  }
  return rows;
}

const MetricsRow* find_metric(const std::vector<MetricsRow>& rows, const std::string& controller, int cycle,
                              const std::string& channel) {
  for (const MetricsRow& r : rows)
    if (r.controller == controller && r.cycle == cycle && r.channel == channel) return &r;
  return nullptr;
}

}  // namespace armbench::experiment
