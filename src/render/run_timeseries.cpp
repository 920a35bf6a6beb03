#include "render/run_timeseries.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include "common/csv_columns.hpp"
#include "render/render_error.hpp"

namespace armbench::render {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

RunTimeseries read_run_timeseries(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw RenderError("cannot open time series " + csv.string());
  RunTimeseries run;
  run.file = csv;
  std::string line;
  if (!std::getline(in, line)) throw RenderError(csv.string() + ": empty file, expected a header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::map<std::string, std::size_t, std::less<>> column;
  std::vector<std::string> header;  // owned copies: `line` is reused for the data rows
  for (std::string_view cell : split(line)) header.emplace_back(cell);
  for (std::size_t i = 0; i < header.size(); ++i) column.emplace(header[i], i);
  auto find = [&](const std::string& name, bool required) -> std::optional<std::size_t> {
    const auto it = column.find(name);
    if (it == column.end()) {
      if (required) throw RenderError(csv.string() + ":1: missing column '" + name + "'");
      return std::nullopt;
    }
    return it->second;
  };
  const std::size_t t_col = *find(std::string(csv_columns::kTime), true);
  std::array<std::optional<std::size_t>, kNumJoints> ref_col, meas_col;
  bool any_joint = false;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const std::string ref_name = csv_columns::joint_position(j, "ref"), meas_name = csv_columns::joint_position(j, "meas");
    ref_col[j] = find(ref_name, false);
    meas_col[j] = find(meas_name, false);
    if (ref_col[j].has_value() != meas_col[j].has_value())
      throw RenderError(csv.string() + ":1: column " + (ref_col[j] ? meas_name : ref_name) + " is missing");
    any_joint = any_joint || meas_col[j].has_value();
  }
  if (!any_joint) throw RenderError(csv.string() + ":1: missing column '" + csv_columns::joint_position(0, "meas") +
                                       "' (no joint columns at all)");
  std::array<std::optional<std::size_t>, 3> tref_col, tmeas_col;
  const char* axes[3] = {"X", "Y", "Z"};
  int tool_cols = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    tref_col[a] = find(csv_columns::tool_position(axes[a], "ref"), false);
    tmeas_col[a] = find(csv_columns::tool_position(axes[a], "meas"), false);
    tool_cols += tref_col[a].has_value() + tmeas_col[a].has_value();
  }
  if (tool_cols != 0 && tool_cols != 6)
    throw RenderError(csv.string() +
                      ":1: incomplete tool columns (need all of X_ref_mm,X_meas_mm,Y_ref_mm,Y_meas_mm,Z_ref_mm,Z_meas_mm)");
  run.has_tool = tool_cols == 6;

  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw RenderError(csv.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                        " cells, the header has " + std::to_string(header.size()));
    auto number = [&](std::size_t col) {
      double v = 0.0;
      const std::string_view cell = cells[col];
      const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (res.ec != std::errc() || res.ptr != cell.data() + cell.size() || !std::isfinite(v))
        throw RenderError(csv.string() + ":" + std::to_string(line_no) + ": column '" + header[col] +
                          "': not a finite number: '" + std::string(cell) + "'");
      return v;
    };
    run.t.push_back(number(t_col));
    JointRow ref{}, meas{};
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      if (meas_col[j]) {
        ref[j] = number(*ref_col[j]);
        meas[j] = number(*meas_col[j]);
      }
    }
    run.q_ref.push_back(ref);
    run.q_meas.push_back(meas);
    if (run.has_tool) {
      std::array<double, 3> r{}, m{};
      for (std::size_t a = 0; a < 3; ++a) {
        r[a] = number(*tref_col[a]);
        m[a] = number(*tmeas_col[a]);
      }
      run.tool_ref.push_back(r);
      run.tool_meas.push_back(m);
    }
  }
  if (run.t.empty()) throw RenderError(csv.string() + ": no data rows after the header");
  return run;
}

std::vector<int> recorded_cycles(const std::filesystem::path& case_dir, const std::string& controller) {
  std::vector<int> cycles;
  std::error_code ec;
  if (!std::filesystem::is_directory(case_dir, ec)) return cycles;
  const std::string prefix = "timeseries_" + controller + "_c";
  for (const auto& entry : std::filesystem::directory_iterator(case_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() + 4 || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - 4, 4, ".csv") != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 4);
    int n = 0;
    const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (res.ec == std::errc() && res.ptr == digits.data() + digits.size()) cycles.push_back(n);
  }
  std::sort(cycles.begin(), cycles.end());
  return cycles;
}

std::filesystem::path timeseries_path(const std::filesystem::path& case_dir, const std::string& controller,
                                      std::optional<int> cycle) {
  std::error_code ec;
  if (!std::filesystem::is_directory(case_dir, ec))
    throw RenderError("run directory " + case_dir.string() + " does not exist or is not a directory");
  const std::vector<int> cycles = recorded_cycles(case_dir, controller);
  if (cycles.empty()) {
    std::string present;
    for (const auto& entry : std::filesystem::directory_iterator(case_dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("timeseries_", 0) == 0) present += (present.empty() ? "" : ", ") + name;
    }
    throw RenderError("run directory " + case_dir.string() + " has no timeseries_" + controller +
                      "_c<N>.csv (time series present: " + (present.empty() ? "none" : present) + ")");
  }
  const int chosen = cycle.value_or(cycles.back());
  if (std::find(cycles.begin(), cycles.end(), chosen) == cycles.end()) {
    std::string list;
    for (int c : cycles) list += (list.empty() ? "" : ", ") + std::to_string(c);
    throw RenderError("run directory " + case_dir.string() + " has no cycle " + std::to_string(chosen) + " of " +
                      controller + " (recorded cycles: " + list + ")");
  }
  return case_dir / ("timeseries_" + controller + "_c" + std::to_string(chosen) + ".csv");
}

}  // namespace armbench::render
