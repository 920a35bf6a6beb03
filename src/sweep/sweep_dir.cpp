// A sweep's output directory (see sweep_dir.hpp).
#include "sweep/sweep_dir.hpp"

#include <fstream>
#include <sstream>

#include "common/config_error.hpp"
#include "experiment/manifest.hpp"
#include "experiment/results_format.hpp"
#include "experiment/staging_dir.hpp"
#include "sweep/sweep_sqlite.hpp"
#include "sweep/sweep_table.hpp"

namespace armbench::sweep {
namespace {

namespace fs = std::filesystem;

std::optional<nlohmann::json> read_json(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(file, ec)) || fs::file_size(file, ec) > (64u << 20)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string(), 0, "", "", "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::optional<SweepDirInfo> read_sweep_dir(const fs::path& dir) {
  const std::optional<nlohmann::json> j = read_json(dir / experiment::kManifestFileName);
  if (!j || j->value("armbench_output", "") != "sweep") return std::nullopt;
  SweepDirInfo info;
  try {
    info.name = j->at("sweep").get<std::string>();
    info.sha256 = j->at("sweep_sha256").get<std::string>();
    info.points = j->at("points").get<std::size_t>();
    info.columns = j->at("columns").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  return info;
}

void write_sweep_manifest(const fs::path& dir, const SweepDirInfo& info, const fs::path& sweep_file,
                          const std::vector<std::string>& argv) {
  experiment::ManifestInputs mi;
  mi.case_name = info.name;
  mi.input_files = {sweep_file};
  mi.argv = argv;
  nlohmann::json m = experiment::make_manifest(mi);
  for (const char* run_only :
       {"case", "controllers", "seed", "resolved_configuration", "wall_time_s", "simulated_time_s", "real_time_factor"})
    m.erase(run_only);             // a run's fields: each point's manifest and table say what ran
  m["armbench_output"] = "sweep";  // what the --out policy recognises (output_policy.hpp)
  m["sweep"] = info.name;
  m["sweep_file"] = fs::absolute(sweep_file).lexically_normal().string();
  m["sweep_sha256"] = info.sha256;
  m["points"] = info.points;
  m["columns"] = info.columns;
  experiment::write_file_atomically(dir / experiment::kManifestFileName, m.dump(2) + "\n");
}

fs::path point_file(const fs::path& dir, std::size_t point, const char* extension) {
  return dir / kPointsDirName / (point_stem(point) + extension);
}

bool point_done(const fs::path& dir, std::size_t point, const std::string& sha256) {
  const std::optional<nlohmann::json> j = read_json(point_file(dir, point, ".json"));
  std::error_code ec;
  return j && j->value("sweep_sha256", "") == sha256 && j->value("point", std::size_t{0}) == point &&
         fs::is_regular_file(point_file(dir, point, ".csv"), ec);
}

std::vector<std::size_t> missing_points(const fs::path& dir, const SweepDirInfo& info) {
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < info.points; ++p)
    if (!point_done(dir, p, info.sha256)) out.push_back(p);
  return out;
}

std::string ranges_text(const std::vector<std::size_t>& points) {
  std::string s;
  for (std::size_t i = 0; i < points.size();) {
    std::size_t j = i;
    while (j + 1 < points.size() && points[j + 1] == points[j] + 1) ++j;
    s.append(s.empty() ? "" : ", ").append(std::to_string(points[i]));
    if (j > i) s.append("-").append(std::to_string(points[j]));
    i = j + 1;
  }
  return s;
}

std::size_t write_table(const fs::path& dir, const SweepDirInfo& info, bool done_only) {
  std::string table = table_header(info.columns);
  std::size_t rows = 0;
  for (std::size_t p = 0; p < info.points; ++p) {
    if (done_only && !point_done(dir, p, info.sha256)) continue;
    const std::string text = read_all(point_file(dir, p, ".csv"));
    for (char c : text) rows += c == '\n' ? 1 : 0;
    table += text;
  }
  write_sqlite_table(dir, table, info.points);  // first: table.csv, written last, stays the mark of a finished table
  experiment::write_file_atomically(dir / kTableFileName, table);
  return rows;
}

}  // namespace armbench::sweep
