#pragma once
// `armbench export`: a run directory for MATLAB and fuzzylite users, in a directory of its own.
//
// Inputs : ExportOptions: the run directory (of `armbench run` or armbench.run()), the case file it
//          was run from (the controllers' configurations), --out and --force.
// Output : <out>/results.mat (mat_file.hpp), <out>/<controller>_J<i>.fis and .fll for every fuzzy
//          joint of every controller of the run with a fuzzy law (fuzzy_system_files.hpp), and
//          <out>/manifest.json ("armbench_output": "export", the inputs, the overrides, the files). Written in a
//          staging directory and published by one rename; the --out policy (output_policy.hpp)
//          applies, with the run directory and the case file as inputs.
// Errors : ConfigError for a bad case file or override, or a run directory whose manifest.json
//          lists other overrides than ExportOptions::overrides; OutputRefused; std::runtime_error
//          naming the file.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/overrides.hpp"

namespace armbench::exporting {

struct ExportOptions {
  std::filesystem::path run_dir, case_yaml, out;
  /// --set: the overrides the run was made with (its manifest.json "overrides"), which give the
  /// controllers' configurations; a run made with others (or with none when these are given) is refused.
  experiment::Overrides overrides = {};
  bool force = false;
};

struct ExportResult {
  std::filesystem::path dir;
  std::vector<std::string> files;  ///< names inside dir, in the order written
};

ExportResult export_run(const ExportOptions& options);

}  // namespace armbench::exporting
