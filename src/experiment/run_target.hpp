#pragma once
// The checks of a run before its first simulation step, shared by `armbench run` (src/app) and
// the Python module's run() (python/): the case file is read, every input it names is listed
// (model files, the learned-state directory, `extra_inputs` such as a thresholds file), and the
// --out policy (output_policy.hpp) is applied to options.out.
//
// Inputs : the case YAML, the RunOptions of the run (out, initial_state_dir), --force, extra inputs.
// Output : the case as read (with options.overrides); ConfigError for a bad case file, OutputRefused when options.out
// may
//          not be written. Nothing is created, moved or deleted.
#include <filesystem>
#include <vector>

#include "experiment/case_config.hpp"
#include "experiment/case_runner.hpp"

namespace armbench::experiment {

CaseConfig check_run_target(const std::filesystem::path& case_yaml, const RunOptions& options, bool force,
                            const std::vector<std::filesystem::path>& extra_inputs = {});

}  // namespace armbench::experiment
