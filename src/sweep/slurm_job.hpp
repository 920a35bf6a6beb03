#pragma once
// `armbench sweep slurm SWEEP.yaml --out DIR --tasks N`: a Slurm job array that runs the sweep's
// shards and a merge job that runs after it.
//
// Inputs : SlurmOptions (absolute paths are written into the scripts: the nodes must see the
//          same armbench, sweep file, case and model files, and DIR: a filesystem the nodes share).
// Output : the text of two sbatch scripts:
//   array  #SBATCH --array=1-N, --cpus-per-task=C (and --partition, --time, every --sbatch-arg);
//          task I runs `armbench sweep SWEEP --out DIR --shard I/N --jobs $SLURM_CPUS_PER_TASK`,
//          log DIR/slurm/task-<I>.log. A task that dies is rerun by resubmitting: it resumes.
//   merge  `armbench sweep merge DIR`, submitted with --dependency=afterany:<array job>, so it
//          runs when every task ended and reports the missing points of failed ones.
// submit_slurm_jobs writes both into DIR/slurm/ and submits them with sbatch --parsable (the
// array first, the merge with its job id); errors (no sbatch, a refused job) name the command.
#include <filesystem>
#include <string>
#include <vector>

namespace armbench::sweep {

struct SlurmOptions {
  std::filesystem::path armbench, sweep_file, out;  ///< absolute
  std::string job_name;
  std::size_t tasks = 1;
  int cpus_per_task = 1;
  std::string partition, time;
  std::vector<std::string> sbatch_args;  ///< extra #SBATCH lines, e.g. "--mem=4G"
  std::string sbatch = "sbatch";         ///< the program that submits (tests: a path)
};

std::string array_script(const SlurmOptions& o);
std::string merge_script(const SlurmOptions& o);

struct SubmittedJobs {
  std::string array_job, merge_job;
};
SubmittedJobs submit_slurm_jobs(const SlurmOptions& o);

/// Why DIR (or, while it does not exist, its nearest existing ancestor) is on a filesystem that
/// is certainly not shared between nodes (tmpfs, ramfs), else empty. `sweep slurm` refuses such
/// an --out unless --allow-local-out (a "cluster" of this one machine). A node-local disk cannot
/// be told from a network filesystem in general: that stays the user's to know.
std::string node_local_filesystem(const std::filesystem::path& dir);

}  // namespace armbench::sweep
