#pragma once
// The `--out` policy shared by every command that writes a results directory (run, reproduce,
// render, sweep, export, identify, readings, armbench-rt): what may be replaced, what is refused.
//
// Inputs : the --out path, the kind of output the command writes, whether --force was given, and
//          every input file the command reads.
// Output : nothing when writing there is safe; otherwise OutputRefused naming the path and the
//          reason, thrown before anything is created, moved or deleted.
// Rules  (as careful tools such as git clone, rsync and dpkg do: refuse rather than guess):
//          - a path that does not exist, or an empty directory: accepted;
//          - a previous armbench output of the same kind (recognised by its manifest.json):
//            replaced only with --force;
//          - anything else that exists is refused, --force or not: a non-empty directory that is
//            not an armbench output, a regular file, a device, a FIFO, a socket, a symbolic link,
//            `/`, the home directory or one of its ancestors, the working directory or one of its
//            ancestors, and any directory holding one of the command's input files.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace armbench::experiment {

/// What a results directory holds; written as "armbench_output" into its manifest.json.
enum class OutputKind { run, reproduce, render, sweep, exported, rt, identify, readings };  ///< exported: "export"

const char* output_kind_name(OutputKind kind);

class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The kind of armbench output `dir` holds, from its manifest.json; nullopt when it is not one.
/// Manifests written before the "armbench_output" key existed are recognised by their fields
/// (a run: "case" with main's "tool": "armbench", or "case", "git_commit", "input_files"; a reproduction:
/// paper_comparison.csv, claims.csv and a run manifest in case1/); identifications and readings
/// written before they had a manifest by their files (report.md, parameters.csv, history.csv and
/// fit.csv; readings.csv and readings.md).
std::optional<OutputKind> recognise_output(const std::filesystem::path& dir);

/// Throws OutputRefused unless writing `kind` to `out` is allowed by the rules above.
/// The manifest.json of an output that has no run manifest (identify, readings): "tool",
/// "armbench_output", "armbench_version" and the input file it was made from (`input_key`).
void write_output_manifest(const std::filesystem::path& dir, OutputKind kind, const std::string& input_key,
                           const std::filesystem::path& input);

void check_output_target(const std::filesystem::path& out, OutputKind kind, bool force,
                         const std::vector<std::filesystem::path>& inputs);

}  // namespace armbench::experiment
