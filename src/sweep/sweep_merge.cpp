// Merging sweep shards (see sweep_merge.hpp).
#include "sweep/sweep_merge.hpp"

#include <fstream>
#include <sstream>

#include "common/config_error.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/staging_dir.hpp"
#include "sweep/sweep_dir.hpp"
#include "sweep/sweep_table.hpp"

namespace armbench::sweep {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SweepDirInfo checked_info(const fs::path& dir, const SweepDirInfo* first) {
  const std::optional<SweepDirInfo> info = read_sweep_dir(dir);
  if (!info) throw ConfigError(dir.string(), 0, "", "", "not an armbench sweep directory (no sweep manifest.json)");
  if (first && info->sha256 != first->sha256)
    throw ConfigError(dir.string(), 0, "sweep_sha256", info->sha256,
                      "a shard of another sweep file than the first directory's (" + first->sha256 + ")");
  return *info;
}

// OUT when it is not one of the inputs: new or empty (or a previous sweep output with nothing
// else), made a sweep directory of the same sweep.
void prepare_out(const fs::path& out, const std::vector<fs::path>& dirs, const SweepDirInfo& info,
                 const std::vector<std::string>& argv) {
  const std::optional<SweepDirInfo> found = read_sweep_dir(out);
  if (found && found->sha256 == info.sha256) return;
  experiment::check_output_target(out, experiment::OutputKind::sweep, false, dirs);
  fs::create_directories(out / kPointsDirName);
  std::ifstream in(dirs.front() / "manifest.json", std::ios::binary);
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  write_sweep_manifest(out, info, m.is_object() ? fs::path(m.value("sweep_file", "")) : fs::path(), argv);
}

}  // namespace

MergeSummary merge_sweeps(const std::vector<fs::path>& dirs, const fs::path& out_arg, bool allow_missing,
                          const std::vector<std::string>& argv) {
  if (dirs.empty()) throw ConfigError("sweep merge", 0, "", "", "no directories to merge");
  const SweepDirInfo info = checked_info(dirs.front(), nullptr);
  for (const fs::path& d : dirs) checked_info(d, &info);
  MergeSummary sum;
  sum.out = out_arg.empty() ? dirs.front() : out_arg;
  sum.points = info.points;
  prepare_out(sum.out, dirs, info, argv);
  for (std::size_t p = 0; p < info.points; ++p) {
    if (point_done(sum.out, p, info.sha256)) continue;
    bool found = false;
    for (const fs::path& d : dirs) {
      if (!point_done(d, p, info.sha256)) continue;
      experiment::write_file_atomically(point_file(sum.out, p, ".csv"), read_all(point_file(d, p, ".csv")));
      experiment::write_file_atomically(point_file(sum.out, p, ".json"), read_all(point_file(d, p, ".json")));
      ++sum.copied;
      found = true;
      break;
    }
    if (!found) sum.missing.push_back(p);
  }
  if (!sum.missing.empty() && !allow_missing) return sum;
  write_table(sum.out, info, /*done_only=*/!sum.missing.empty());  // with missing points: the points there are
  sum.table_written = true;
  return sum;
}

}  // namespace armbench::sweep
