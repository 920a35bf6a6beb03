// Running a sweep's points on threads, resumably (see sweep_runner.hpp).
#include "sweep/sweep_runner.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

#include "experiment/cli_support.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/staging_dir.hpp"
#include "sweep/sweep_dir.hpp"
#include "sweep/sweep_point.hpp"
#include "sweep/sweep_table.hpp"

namespace armbench::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One progress line per finished point, at most one a second (and the last), with an ETA.
class Progress {
 public:
  Progress(std::string name, std::size_t total, bool quiet) : name_(std::move(name)), total_(total), quiet_(quiet) {}
  void point_done(bool failed) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    failed_ += failed ? 1 : 0;
    const double elapsed = seconds_since(start_);
    if (quiet_ || (done_ < total_ && elapsed - last_ < 1.0)) return;
    last_ = elapsed;
    const double eta = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
    char line[256];
    std::snprintf(line, sizeof line, "[sweep %s] %zu/%zu points, %zu failed, %.1f s elapsed, ETA %.0f s\n",
                  name_.c_str(), done_, total_, failed_, elapsed, eta);
    std::cerr << line << std::flush;
  }

 private:
  std::string name_;
  std::size_t total_, done_ = 0, failed_ = 0;
  bool quiet_;
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now();
  double last_ = -1.0;
};

SweepDirInfo dir_info(const PreparedSweep& s) { return {s.spec.name, s.spec.sha256, s.points.size(), s.columns}; }

// DIR new, empty, or a sweep of another file replaced with --force: a fresh sweep directory.
void create_sweep_dir(const PreparedSweep& s, const fs::path& out, bool force, const std::vector<std::string>& argv) {
  experiment::check_output_target(out, experiment::OutputKind::sweep, force, s.input_files);
  experiment::StagingDir staging(out);  // the old tree (if any) goes in one rename
  fs::create_directories(staging.path() / kPointsDirName);
  write_sweep_manifest(staging.path(), dir_info(s), s.spec.file, argv);
  staging.commit();
}

// Resumes when DIR is a sweep of this very file, else creates it under the --out policy.
void open_sweep_dir(const PreparedSweep& s, const fs::path& out, bool force, const std::vector<std::string>& argv) {
  const std::optional<SweepDirInfo> found = read_sweep_dir(out);
  if (found && found->sha256 == s.spec.sha256) {
    fs::create_directories(out / kPointsDirName);
    return;
  }
  create_sweep_dir(s, out, force, argv);
}

void write_point(const fs::path& out, std::size_t index, PointResult& r, double wall_s) {
  r.manifest["wall_time_s"] = wall_s;
  experiment::write_file_atomically(point_file(out, index, ".csv"), r.rows);
  experiment::write_file_atomically(point_file(out, index, ".json"), r.manifest.dump(2) + "\n");  // done
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto number = [&](const std::string& s) -> std::size_t {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return 0;
    return static_cast<std::size_t>(std::stoul(s));
  };
  Shard sh;
  if (slash != std::string::npos) sh = {number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (slash == std::string::npos || sh.index < 1 || sh.count < 1 || sh.index > sh.count || sh.count > 100000)
    throw experiment::UsageError("--shard '" + text.substr(0, 40) + "': expected I/N with 1 <= I <= N (shard I of N)");
  return sh;
}

std::size_t initialise_sweep_dir(const fs::path& sweep_file, const fs::path& out, bool force,
                                 const std::vector<std::string>& argv) {
  const PreparedSweep s = prepare_sweep(sweep_file);
  open_sweep_dir(s, out, force, argv);
  return s.points.size();
}

SweepSummary run_sweep(const fs::path& sweep_file, const SweepOptions& o) {
  const Clock::time_point start = Clock::now();
  const PreparedSweep s = prepare_sweep(sweep_file);  // every point checked before anything runs
  open_sweep_dir(s, o.out, o.force, o.argv);
  SweepSummary sum;
  sum.points = s.points.size();
  std::vector<std::size_t> todo;
  for (std::size_t p = 0; p < s.points.size(); ++p) {
    if (o.shard && p % o.shard->count != o.shard->index - 1) continue;
    ++sum.selected;
    if (point_done(o.out, p, s.spec.sha256))
      ++sum.skipped;
    else
      todo.push_back(p);
  }
  Progress progress(s.spec.name, todo.size(), o.quiet);
  std::atomic<std::size_t> next{0}, failed{0};
  std::mutex sim_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      const Clock::time_point t0 = Clock::now();
      PointResult r = run_point(s, s.points[todo[i]]);
      write_point(o.out, todo[i], r, seconds_since(t0));
      if (r.failed) ++failed;
      {
        std::lock_guard<std::mutex> lock(sim_mutex);
        sum.simulated_time_s += r.simulated_time_s;
      }
      progress.point_done(r.failed);
    }
  };
  const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  sum.ran = todo.size();
  sum.failed = failed;
  if (!o.shard) {  // a shard leaves the table to `sweep merge` (shards may run at the same time)
    write_table(o.out, dir_info(s));
    sum.table_written = true;
  }
  sum.wall_time_s = seconds_since(start);
  return sum;
}

}  // namespace armbench::sweep
