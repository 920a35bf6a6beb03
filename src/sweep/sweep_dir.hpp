#pragma once
// A sweep's output directory: manifest.json, points/pNNNNNN.{csv,json}, table.csv.
//
//   manifest.json   "tool": "armbench", "armbench_output": "sweep", "sweep", "sweep_file",
//                   "sweep_sha256" (shards, resumed runs and merges must agree on it), "points"
//                   (the count), "columns" (the axis columns), plus make_manifest's provenance
//                   (argv, git, build, machine, input_files: the sweep file, library versions)
//   points/         one .csv (the point's table rows) and one .json (its manifest; written last,
//                   it marks the point done) per finished point, each written atomically
//   table.csv       the header and every point's rows in point order (sweep_table.hpp)
//   table.sqlite    the same table as SQLite, with a table of the points (sweep_sqlite.hpp)
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace armbench::sweep {

struct SweepDirInfo {
  std::string name, sha256;
  std::size_t points = 0;
  std::vector<std::string> columns;
};

/// The sweep manifest of `dir`, or nullopt when `dir` holds none (or another kind of output).
std::optional<SweepDirInfo> read_sweep_dir(const std::filesystem::path& dir);
void write_sweep_manifest(const std::filesystem::path& dir, const SweepDirInfo& info,
                          const std::filesystem::path& sweep_file, const std::vector<std::string>& argv);

std::filesystem::path point_file(const std::filesystem::path& dir, std::size_t point, const char* extension);
/// Whether point `point` is done in `dir` (its .json names this sweep and its .csv is there).
bool point_done(const std::filesystem::path& dir, std::size_t point, const std::string& sha256);
/// The points of 0..count-1 that are not done in `dir`.
std::vector<std::size_t> missing_points(const std::filesystem::path& dir, const SweepDirInfo& info);
/// "3, 5-7, 12": a compact list for messages.
std::string ranges_text(const std::vector<std::size_t>& points);

/// table.csv and table.sqlite (sweep_sqlite.hpp) from every point file, each atomically; all must be
/// done unless `done_only` (a partial merge: the points there are). Returns the row count.
std::size_t write_table(const std::filesystem::path& dir, const SweepDirInfo& info, bool done_only = false);

}  // namespace armbench::sweep
