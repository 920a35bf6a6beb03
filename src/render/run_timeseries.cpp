#include "render/run_timeseries.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include "common/split.hpp"
#include "experiment/results_format.hpp"
#include "render/render_error.hpp"

namespace armbench::render {
namespace {

namespace fmt = armbench::experiment;  // the results format: file and column names

// Where each column this reader draws sits in the header.
struct ColumnIndex {
  std::vector<std::string> header;  ///< owned copies: the line buffer is reused for the data rows
  std::size_t t = 0;
  std::array<std::optional<std::size_t>, kNumJoints> ref, meas;
  std::array<std::optional<std::size_t>, 3> tool_ref, tool_meas;
  bool has_tool = false;
};

// The header line's columns: t required, J<i>_ref/J<i>_meas in pairs (at least one joint),
// X/Y/Z _ref/_meas all or none.
ColumnIndex index_columns(const std::filesystem::path& csv, const std::string& line) {
  ColumnIndex c;
  std::map<std::string, std::size_t, std::less<>> column;
  for (std::string_view cell : split_at(line, ',')) c.header.emplace_back(cell);
  for (std::size_t i = 0; i < c.header.size(); ++i) column.emplace(c.header[i], i);
  auto find = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = column.find(name);
    if (it == column.end()) return std::nullopt;
    return it->second;
  };
  const auto t = find(std::string(fmt::kTimeColumn));
  if (!t) throw RenderError(csv.string() + ":1: missing column '" + std::string(fmt::kTimeColumn) + "'");
  c.t = *t;
  bool any_joint = false;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const std::string ref_name = fmt::joint_column(j, fmt::kReference),
                      meas_name = fmt::joint_column(j, fmt::kMeasured);
    c.ref[j] = find(ref_name);
    c.meas[j] = find(meas_name);
    if (c.ref[j].has_value() != c.meas[j].has_value())
      throw RenderError(csv.string() + ":1: column " + (c.ref[j] ? meas_name : ref_name) + " is missing");
    any_joint = any_joint || c.meas[j].has_value();
  }
  if (!any_joint)
    throw RenderError(csv.string() + ":1: missing column '" + fmt::joint_column(0, fmt::kMeasured) +
                      "' (no joint columns at all)");
  int tool_cols = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    c.tool_ref[a] = find(fmt::tool_column(fmt::kToolAxes[a], fmt::kReference));
    c.tool_meas[a] = find(fmt::tool_column(fmt::kToolAxes[a], fmt::kMeasured));
    tool_cols += c.tool_ref[a].has_value() + c.tool_meas[a].has_value();
  }
  if (tool_cols != 0 && tool_cols != 6)
    throw RenderError(
        csv.string() +
        ":1: incomplete tool columns (need all of X_ref_mm,X_meas_mm,Y_ref_mm,Y_meas_mm,Z_ref_mm,Z_meas_mm)");
  c.has_tool = tool_cols == 6;
  return c;
}

// One data row's cells as finite numbers; errors name the file, line and column.
class RowReader {
 public:
  RowReader(const std::filesystem::path& csv, const ColumnIndex& columns, std::size_t line_no,
            const std::vector<std::string_view>& cells)
      : csv_(csv), columns_(columns), line_no_(line_no), cells_(cells) {}

  double number(std::size_t col) const {
    double v = 0.0;
    const std::string_view cell = cells_[col];
    const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    if (res.ec != std::errc() || res.ptr != cell.data() + cell.size() || !std::isfinite(v))
      throw RenderError(csv_.string() + ":" + std::to_string(line_no_) + ": column '" + columns_.header[col] +
                        "': not a finite number: '" + std::string(cell) + "'");
    return v;
  }

 private:
  const std::filesystem::path& csv_;
  const ColumnIndex& columns_;
  std::size_t line_no_;
  const std::vector<std::string_view>& cells_;
};

void append_row(const ColumnIndex& c, const RowReader& row, RunTimeseries& run) {
  run.t.push_back(row.number(c.t));
  JointRow ref{}, meas{};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (c.meas[j]) {
      ref[j] = row.number(*c.ref[j]);
      meas[j] = row.number(*c.meas[j]);
    }
  }
  run.q_ref.push_back(ref);
  run.q_meas.push_back(meas);
  if (!run.has_tool) return;
  std::array<double, 3> r{}, m{};
  for (std::size_t a = 0; a < 3; ++a) {
    r[a] = row.number(*c.tool_ref[a]);
    m[a] = row.number(*c.tool_meas[a]);
  }
  run.tool_ref.push_back(r);
  run.tool_meas.push_back(m);
}

std::string comma_list(const std::vector<std::string>& items) {
  std::string list;
  for (const std::string& s : items) list += (list.empty() ? "" : ", ") + s;
  return list;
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
  const ColumnIndex columns = index_columns(csv, line);
  run.has_tool = columns.has_tool;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split_at(line, ',');
    if (cells.size() != columns.header.size())
      throw RenderError(csv.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                        " cells, the header has " + std::to_string(columns.header.size()));
    append_row(columns, RowReader(csv, columns, line_no, cells), run);
  }
  if (run.t.empty()) throw RenderError(csv.string() + ": no data rows after the header");
  return run;
}

std::vector<int> recorded_cycles(const std::filesystem::path& case_dir, const std::string& controller) {
  std::vector<int> cycles;
  std::error_code ec;
  if (!std::filesystem::is_directory(case_dir, ec)) return cycles;
  for (const auto& entry : std::filesystem::directory_iterator(case_dir, ec)) {
    if (const auto cycle = fmt::timeseries_cycle(entry.path().filename().string(), controller))
      cycles.push_back(*cycle);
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
    std::vector<std::string> present;
    for (const auto& entry : std::filesystem::directory_iterator(case_dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(fmt::kTimeseriesPrefix, 0) == 0) present.push_back(name);
    }
    throw RenderError("run directory " + case_dir.string() + " has no " + std::string(fmt::kTimeseriesPrefix) +
                      controller +
                      "_c<N>.csv (time series present: " + (present.empty() ? "none" : comma_list(present)) + ")");
  }
  const int chosen = cycle.value_or(cycles.back());
  if (std::find(cycles.begin(), cycles.end(), chosen) == cycles.end()) {
    std::vector<std::string> list;
    list.reserve(cycles.size());
    for (int c : cycles) list.push_back(std::to_string(c));
    throw RenderError("run directory " + case_dir.string() + " has no cycle " + std::to_string(chosen) + " of " +
                      controller + " (recorded cycles: " + comma_list(list) + ")");
  }
  return case_dir / fmt::timeseries_file_name(controller, chosen);
}

}  // namespace armbench::render
