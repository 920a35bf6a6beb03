#pragma once
// `armbench sweep SWEEP.yaml --out DIR`: every point of a sweep (or one shard of them), in process
// on `jobs` threads, resumable, and the tidy table.
//
// Inputs : the sweep file (sweep_spec.hpp), SweepOptions.
// Work   : prepare_sweep checks every point before anything runs (sweep_point.hpp). DIR is then
//            new or empty           -> created with manifest.json ("armbench_output": "sweep",
//                                      the sweep file's SHA-256, the point count, the columns);
//            a sweep of this file   -> resumed: points whose files exist are skipped;
//            anything else          -> the --out policy (experiment/output_policy.hpp): a sweep of
//                                      another file is replaced only with --force, the rest refused.
//          Points run on `jobs` threads (each takes the next point; one point's cases and
//          controllers in sequence). Each finished point writes points/pNNNNNN.csv (its rows) and
//          then points/pNNNNNN.json (its manifest, the mark that it is done), each atomically, so
//          a kill loses at most the points running. Progress with an ETA on stderr.
//          --shard I/N runs the points p with p mod N = I - 1 (I in 1..N).
// Output : DIR/table.csv (sweep_table.hpp) once every point of the sweep is in DIR (a shard writes
//          only its points; `armbench sweep merge` writes the table). A failed point is recorded
//          and the sweep goes on; the summary counts it (the command then exits 2).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace armbench::sweep {

struct Shard {
  std::size_t index = 1, count = 1;  ///< 1-based index of count
};
/// "I/N" with 1 <= I <= N <= 100000; experiment::UsageError otherwise (exit 1).
Shard parse_shard(const std::string& text);

struct SweepOptions {
  std::filesystem::path out;
  int jobs = 1;
  std::optional<Shard> shard;
  bool force = false, quiet = false;
  std::vector<std::string> argv;  ///< recorded in manifest.json
};

struct SweepSummary {
  std::size_t points = 0;    ///< of the sweep
  std::size_t selected = 0;  ///< of this shard
  std::size_t skipped = 0;   ///< already done (resumed)
  std::size_t ran = 0, failed = 0;
  double wall_time_s = 0.0, simulated_time_s = 0.0;
  bool table_written = false;
};

SweepSummary run_sweep(const std::filesystem::path& sweep_file, const SweepOptions& options);

/// Creates DIR for the sweep (or checks it is one of this sweep file) without running anything:
/// what `sweep slurm` does before it submits the array. Returns the point count.
std::size_t initialise_sweep_dir(const std::filesystem::path& sweep_file, const std::filesystem::path& out, bool force,
                                 const std::vector<std::string>& argv);

}  // namespace armbench::sweep
