#include "experiment/run_target.hpp"

#include "experiment/cli_support.hpp"
#include "experiment/learned_state.hpp"
#include "experiment/output_policy.hpp"

namespace armbench::experiment {

CaseConfig check_run_target(const std::filesystem::path& case_yaml, const RunOptions& options, bool force,
                            const std::vector<std::filesystem::path>& extra_inputs) {
  CaseConfig cfg = load_case(case_yaml, options.overrides);
  std::vector<std::filesystem::path> inputs =
      case_input_paths(cfg, initial_state_dir(cfg, options.out, options.initial_state_dir, false));
  inputs.insert(inputs.end(), extra_inputs.begin(), extra_inputs.end());
  check_output_target(options.out, OutputKind::run, force, inputs);
  return cfg;
}

}  // namespace armbench::experiment
