#pragma once
// `armbench sweep merge DIR... [--out OUT]`: the shards of one sweep into one table.
//
// Inputs : sweep directories (sweep_dir.hpp) of the same sweep file (same SHA-256; a directory of
//          another sweep file, or one that is no sweep output, is refused naming it), OUT (default:
//          the first DIR; a new OUT follows the --out policy).
// Work   : every point done in some DIR but not in OUT is copied into OUT/points (atomically, the
//          .json last), so OUT is then a complete, resumable sweep directory.
// Output : OUT/table.csv when no point is missing (byte-identical to a one-machine run of the same
//          sweep); otherwise MergeSummary::missing lists them and no table is written unless
//          allow_missing (then the table holds the points there are).
#include <filesystem>
#include <vector>

namespace armbench::sweep {

struct MergeSummary {
  std::size_t points = 0, copied = 0;
  std::vector<std::size_t> missing;
  bool table_written = false;
  std::filesystem::path out;
};

MergeSummary merge_sweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                          bool allow_missing, const std::vector<std::string>& argv);

}  // namespace armbench::sweep
