#include "export/mat_file.hpp"

#include <matio.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/csv_fields.hpp"
#include "common/parameter_spec.hpp"
#include "experiment/results_format.hpp"
#include "export/controller_fuzzy_systems.hpp"

namespace fs = std::filesystem;

namespace armbench::exporting {
namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Csv read_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.header = split_csv_fields(line);
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    csv.rows.push_back(split_csv_fields(line));
    if (csv.rows.back().size() != csv.header.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": " + std::to_string(csv.rows.back().size()) +
                               " fields, the header has " + std::to_string(csv.header.size()));
  }
  return csv;
}

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarDeleter>;

matvar_t* doubles(const std::vector<double>& v, std::size_t rows, std::size_t cols, std::size_t pages = 1) {
  std::size_t dims[3] = {rows, cols, pages};
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, pages > 1 ? 3 : 2, dims, const_cast<double*>(v.data()), 0);
}

matvar_t* text(const std::string& s) {
  std::size_t dims[2] = {1, s.size()};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(s.data()), 0);
}

/// A column as doubles when every cell is a number ("true"/"false" as 1/0), else as a cell of char.
matvar_t* column(const Csv& csv, std::size_t c) {
  std::vector<double> values;
  for (const auto& row : csv.rows) {
    const std::string& cell = row[c];
    if (cell == "true" || cell == "false") {
      values.push_back(cell == "true" ? 1.0 : 0.0);
    } else if (const auto v = params::parse_number(cell)) {
      values.push_back(*v);
    } else if (cell.empty()) {
      values.push_back(std::numeric_limits<double>::quiet_NaN());
    } else {
      break;
    }
  }
  if (values.size() == csv.rows.size()) return doubles(values, values.size(), 1);
  std::size_t dims[2] = {csv.rows.size(), 1};
  matvar_t* cell = Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  for (std::size_t r = 0; r < csv.rows.size(); ++r) Mat_VarSetCell(cell, static_cast<int>(r), text(csv.rows[r][c]));
  return cell;
}

/// A struct whose fields are the named variables (each owned by the struct afterwards).
Var make_struct(const char* name, const std::vector<std::pair<std::string, matvar_t*>>& fields) {
  std::vector<const char*> names;
  names.reserve(fields.size());
  for (const auto& f : fields) names.push_back(f.first.c_str());
  std::size_t dims[2] = {1, 1};
  Var s(Mat_VarCreateStruct(name, 2, dims, names.data(), static_cast<unsigned>(names.size())));
  for (const auto& [field, var] : fields) Mat_VarSetStructFieldByName(s.get(), field.c_str(), 0, var);
  return s;
}

Var csv_struct(const char* name, const fs::path& file) {
  const Csv csv = read_csv(file);
  std::vector<std::pair<std::string, matvar_t*>> fields;
  for (std::size_t c = 0; c < csv.header.size(); ++c) fields.emplace_back(csv.header[c], column(csv, c));
  return make_struct(name, fields);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void write_run_mat(const fs::path& run_dir, const std::map<std::string, control::ControllerConfig>& controllers,
                   const fs::path& mat_file) {
  std::vector<std::pair<std::string, matvar_t*>> series, learned, tables;
  for (const auto& [name, cfg] : controllers) {
    for (const auto& entry : fs::directory_iterator(run_dir))
      if (const auto cycle = experiment::timeseries_cycle(entry.path().filename().string(), name))
        series.emplace_back(name + "_c" + std::to_string(*cycle), csv_struct(nullptr, entry.path()).release());
    const fs::path state = run_dir / experiment::learned_state_file_name(name);
    if (!fs::exists(state)) continue;
    const std::string state_text = read_text(state);
    learned.emplace_back(name, text(state_text));
    const auto systems = controller_fuzzy_systems(cfg, name, state_text);
    if (systems.empty()) continue;
    std::vector<double> data;  // column-major 7 x 7 x P
    for (const auto& s : systems)
      for (int col = 0; col < control::kNumLabels; ++col)
        for (int row = 0; row < control::kNumLabels; ++row) data.push_back(s.table[row][col]);
    tables.emplace_back(name, doubles(data, control::kNumLabels, control::kNumLabels, systems.size()));
  }
  Var metrics = csv_struct("metrics", run_dir / std::string(experiment::kMetricsFileName));
  Var vars[] = {std::move(metrics), make_struct("timeseries", series), make_struct("learned", learned),
                make_struct("rule_tables", tables)};
  const fs::path tmp = mat_file.string() + ".tmp";
  mat_t* mat = Mat_CreateVer(tmp.c_str(), nullptr, MAT_FT_MAT5);
  if (mat == nullptr) throw std::runtime_error(mat_file.string() + ": cannot be created");
  bool ok = true;
  for (auto& v : vars) ok = ok && Mat_VarWrite(mat, v.get(), MAT_COMPRESSION_NONE) == 0;
  Mat_Close(mat);
  if (!ok) {
    fs::remove(tmp);
    throw std::runtime_error(mat_file.string() + ": write failed");
  }
  fs::rename(tmp, mat_file);
}

}  // namespace armbench::exporting
