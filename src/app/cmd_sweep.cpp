// `armbench sweep SWEEP.yaml --out DIR`, `armbench sweep merge DIR...`, `armbench sweep slurm ...`:
// many runs of cases over grids, random samples and noise seeds (src/sweep).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli_validators.hpp"
#include "app/command_registry.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/output_policy.hpp"
#include "sweep/slurm_job.hpp"
#include "sweep/sweep_dir.hpp"
#include "sweep/sweep_merge.hpp"
#include "sweep/sweep_runner.hpp"
#include "sweep/sweep_spec.hpp"

namespace {

using namespace armbench;
namespace fs = std::filesystem;

struct SweepArgs {
  std::string file, out, shard;
  int jobs = 0;
  bool force = false, quiet = false;
};
struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool allow_missing = false;
};
struct SlurmArgs {
  std::string file, out, partition, time, sbatch = "sbatch";
  std::vector<std::string> sbatch_args;
  int tasks = 1, cpus = 1;
  bool dry_run = false, force = false, allow_local_out = false;
};

int default_jobs() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

int run_sweep_command(const SweepArgs& a) {
  if (a.file.empty())
    throw experiment::UsageError("sweep: a sweep file is required (armbench sweep SWEEP.yaml --out DIR)");
  if (a.out.empty()) throw experiment::UsageError("sweep: --out is required");
  sweep::SweepOptions o;
  o.out = a.out;
  o.jobs = a.jobs > 0 ? a.jobs : default_jobs();
  if (!a.shard.empty()) o.shard = sweep::parse_shard(a.shard);
  o.force = a.force;
  o.quiet = a.quiet;
  o.argv = app::invocation_argv();
  const sweep::SweepSummary s = sweep::run_sweep(a.file, o);
  char line[400];
  std::snprintf(line, sizeof line,
                "sweep: %zu of %zu points in this run (%zu resumed), %zu failed; %.1f s simulated in %.2f s wall "
                "(%.1f simulated s per wall s, %d jobs)%s%s\n",
                s.ran, s.selected, s.skipped, s.failed, s.simulated_time_s, s.wall_time_s,
                s.wall_time_s > 0 ? s.simulated_time_s / s.wall_time_s : 0.0, o.jobs, s.table_written ? " -> " : "",
                s.table_written ? (fs::path(a.out) / "table.csv").c_str() : "");
  std::cout << line;
  return s.failed > 0 ? app::kExitError : 0;
}

int run_merge_command(const MergeArgs& a) {
  std::vector<fs::path> dirs(a.dirs.begin(), a.dirs.end());
  const sweep::MergeSummary s = sweep::merge_sweeps(dirs, a.out, a.allow_missing, app::invocation_argv());
  std::cout << "sweep merge: " << (s.points - s.missing.size()) << "/" << s.points << " points in " << s.out.string()
            << " (" << s.copied << " copied)" << (s.table_written ? ", wrote table.csv" : "") << "\n";
  if (s.missing.empty()) return 0;
  std::cerr << "armbench: error: " << s.missing.size() << " point(s) missing: " << sweep::ranges_text(s.missing)
            << " (rerun their shards: they resume)" << (s.table_written ? "" : "; no table written") << "\n";
  return app::kExitError;
}

fs::path own_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::absolute(app::invocation_argv().front()) : p;
}

int run_slurm_command(const SlurmArgs& a) {
  sweep::SlurmOptions o;
  o.armbench = own_executable();
  o.sweep_file = fs::absolute(a.file).lexically_normal();
  o.out = fs::absolute(a.out).lexically_normal();
  o.tasks = static_cast<std::size_t>(a.tasks);
  o.cpus_per_task = a.cpus;
  o.partition = a.partition;
  o.time = a.time;
  o.sbatch_args = a.sbatch_args;
  o.sbatch = a.sbatch;
  const sweep::SweepSpec spec = sweep::load_sweep(o.sweep_file);  // a bad sweep file submits nothing
  o.job_name = "armbench-" + spec.name;
  if (const std::string local = sweep::node_local_filesystem(o.out); !local.empty()) {  // before anything is created
    if (!a.allow_local_out) throw experiment::OutputRefused("sweep slurm --out: " + local);
    std::cerr << "armbench: warning: " << local << " (--allow-local-out)\n";
  }
  if (a.dry_run) {
    std::cout << "# " << (o.out / "slurm/array.sbatch").string() << "\n"
              << sweep::array_script(o) << "\n# " << (o.out / "slurm/merge.sbatch").string()
              << " (--dependency=afterany:<array job>)\n"
              << sweep::merge_script(o);
    return 0;
  }
  const std::size_t points = sweep::initialise_sweep_dir(o.sweep_file, o.out, a.force, app::invocation_argv());
  const sweep::SubmittedJobs j = sweep::submit_slurm_jobs(o);
  std::cout << "sweep slurm: " << points << " points in " << a.tasks << " tasks: array job " << j.array_job
            << ", merge job " << j.merge_job << " -> " << (o.out / "table.csv").string() << "\n";
  return 0;
}

void add_merge(CLI::App* sweep_cmd, const std::shared_ptr<MergeArgs>& m) {
  CLI::App* merge = sweep_cmd->add_subcommand("merge", "Merge the shards of one sweep into one table");
  merge->add_option("dirs", m->dirs, "sweep directories (shards) of the same sweep file")->required();
  merge->add_option("--out", m->out, "the merged directory (default: the first DIR)");
  merge->add_flag("--allow-missing", m->allow_missing, "write the table even when points are missing (exit 2 still)");
}

void add_slurm(CLI::App* sweep_cmd, const std::shared_ptr<SlurmArgs>& s) {
  CLI::App* slurm = sweep_cmd->add_subcommand(
      "slurm", "Submit the sweep as a Slurm job array (one shard per task) and a dependent merge job");
  slurm->add_option("sweep", s->file, "sweep YAML")->required();
  slurm->add_option("--out", s->out, "sweep directory, on a filesystem every node shares")->required();
  slurm->add_option("--tasks", s->tasks, "array tasks (shards), 1..100000")->check(app::plain_integer(1, 100000));
  slurm->add_option("--cpus-per-task", s->cpus, "threads per task (--jobs of each shard)")
      ->check(app::plain_integer(1, 1024));
  slurm->add_option("--partition", s->partition, "Slurm partition");
  slurm->add_option("--time", s->time, "time limit per task, e.g. 00:30:00");
  slurm->add_option("--sbatch-arg", s->sbatch_args, "extra #SBATCH line, repeatable; write it as --sbatch-arg=--mem=4G")
      ->allow_extra_args(false);
  slurm->add_option("--sbatch", s->sbatch, "the sbatch program (default: sbatch on PATH)");
  slurm->add_flag("--dry-run", s->dry_run, "print the two scripts, submit and create nothing");
  slurm->add_flag("--force", s->force, "replace --out when it holds a sweep of another sweep file");
  slurm->add_flag("--allow-local-out", s->allow_local_out,
                  "accept an --out on a memory filesystem (tmpfs, ramfs), which other nodes cannot see");
}

std::function<int()> setup_sweep(CLI::App& root) {
  auto a = std::make_shared<SweepArgs>();
  auto m = std::make_shared<MergeArgs>();
  auto s = std::make_shared<SlurmArgs>();
  CLI::App* cmd = root.add_subcommand(
      "sweep", "Run cases over parameter grids, random samples and noise seeds (SWEEP.yaml), on every core");
  cmd->footer(std::string(app::kExitCodeFooter) + " A failed point or a missing one (merge) exits 2.");
  cmd->add_option("sweep", a->file, "sweep YAML, e.g. experiments/sweeps/robustness.yaml");
  cmd->add_option("--out", a->out, "sweep directory: new, or a sweep of the same file (resumed)");
  cmd->add_option("--jobs", a->jobs, "threads (default: all cores)")->check(app::plain_integer(1, 1024));
  cmd->add_option("--shard", a->shard, "run shard I of N (points p with p mod N = I-1), e.g. 2/8");
  cmd->add_flag("--force", a->force, "replace --out when it holds a sweep of another sweep file");
  cmd->add_flag("--quiet", a->quiet, "no progress on stderr");
  add_merge(cmd, m);
  add_slurm(cmd, s);
  return [cmd, a, m, s]() -> int {
    if (cmd->got_subcommand("merge")) return run_merge_command(*m);
    if (cmd->got_subcommand("slurm")) return run_slurm_command(*s);
    return run_sweep_command(*a);
  };
}

}  // namespace

namespace armbench::app {
std::function<int()> add_sweep_command(CLI::App& root) { return setup_sweep(root); }
}  // namespace armbench::app
