// `armbench run CASE.yaml --out DIR`: one case of the paper on the simulator (src/experiment).
#include <iostream>

#include "app/case_pictures.hpp"
#include "app/cli_validators.hpp"
#include "app/command_registry.hpp"
#include "app/set_option.hpp"

#include <limits>
#include <memory>

#include "experiment/case_config.hpp"
#include "experiment/case_runner.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/learned_state.hpp"
#include "experiment/run_target.hpp"
#include "experiment/thresholds.hpp"
#include "model/robot_model.hpp"

namespace {

using namespace armbench;

struct RunArgs {
  std::string case_file, out, controllers, initial_state, check_thresholds, actuators;
  std::vector<std::string> sets;  ///< --set KEY=VALUE
  int cycles = 0;
  long long seed = -1;
  bool quiet = false, no_render = false, force = false;
  int jobs = 2;
};

/// Every input and the --out policy, before the first simulation step (output_policy.hpp).
void check_run_inputs(const RunArgs& args, const experiment::RunOptions& o,
                      const std::optional<experiment::Thresholds>& thresholds) {
  const experiment::CaseConfig cfg =
      experiment::check_run_target(args.case_file, o, args.force, {args.check_thresholds});
  if (thresholds) {
    std::vector<std::string> names = o.controllers;
    if (names.empty())
      for (const auto& c : cfg.controllers) names.push_back(c.name);
    experiment::check_thresholds_cover(*thresholds, cfg.name, names);
  }
}

// Declares run's options into args; returns --controllers, whose presence (even as '') matters.
CLI::Option* add_run_options(CLI::App* cmd, RunArgs& args) {
  cmd->footer(armbench::app::kExitCodeFooter);
  cmd->add_option("case", args.case_file, "case YAML, e.g. experiments/case1.yaml")->required();
  cmd->add_option("--out", args.out,
                  "new results directory (an existing one only with --force, and only a previous run's)")
      ->required();
  cmd->add_flag("--force", args.force, "replace --out when it holds a previous armbench run output");
  CLI::Option* controllers_option =
      cmd->add_option("--controllers", args.controllers, "comma-separated subset, e.g. sofc,sfrbfnc");
  cmd->add_option("--cycles", args.cycles, "run exactly N learning cycles per controller (no long run), 1..1000")
      ->check(armbench::app::plain_integer(1, 1000));  // the case file's own bound (case_config.cpp)
  cmd->add_option("--seed", args.seed, "override the case's seed")
      ->check(armbench::app::plain_integer(0, static_cast<std::uint64_t>(std::numeric_limits<long long>::max())));
  cmd->add_option("--actuators", args.actuators, "drive-train model instead of the case's model.actuators");
  armbench::app::add_set_option(cmd, args.sets);
  cmd->add_option("--initial-state", args.initial_state,
                  "directory with learned_<controller>.txt (overrides initial_state_from)");
  cmd->add_option("--check-thresholds", args.check_thresholds,
                  "thresholds YAML; exit 3 when a bound is exceeded (table on stdout)");
  cmd->add_option("--jobs", args.jobs, "controller runs in parallel (default 2)")
      ->check(armbench::app::plain_integer(1, 64));
  cmd->add_flag("--quiet", args.quiet, "no progress on stderr");
  cmd->add_flag("--no-render", args.no_render, "skip the stills / frames / video");
  return controllers_option;
}

std::function<int()> setup_run(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand("run", "Run one case file (experiments/caseN.yaml) on the simulated robot");
  CLI::Option* controllers_option = add_run_options(cmd, *args);
  return [args, controllers_option]() -> int {
    experiment::RunOptions o;
    o.out = args->out;
    if (controllers_option->count() > 0)  // given, even as '': then it must name controllers
      o.controllers = experiment::parse_controller_list(args->controllers);
    if (args->cycles > 0) o.cycles = args->cycles;
    if (args->seed >= 0) o.seed = static_cast<std::uint64_t>(args->seed);
    if (!args->initial_state.empty()) o.initial_state_dir = args->initial_state;
    if (!args->actuators.empty()) o.actuators = args->actuators;
    o.overrides = experiment::parse_overrides(args->sets);
    o.quiet = args->quiet;
    o.jobs = args->jobs;
    o.argv = armbench::app::invocation_argv();
    std::optional<experiment::Thresholds> thresholds;
    if (!args->check_thresholds.empty()) thresholds = experiment::load_thresholds(args->check_thresholds);
    check_run_inputs(*args, o, thresholds);
    int render_status = 0;  // a failed rendering keeps every number but is not a success
    if (!args->no_render)   // into the staged directory: --out appears with its pictures or not at all
      o.before_publish = [&](const std::filesystem::path& staged) {
        render_status = armbench::app::render_case_pictures(args->case_file, staged, "", !args->quiet);
      };
    const experiment::CaseResult r = experiment::run_case(args->case_file, o);
    if (!args->quiet) {
      std::cerr << "[" << r.case_name << "] wrote " << r.dir.string() << ": simulated " << r.simulated_time_s
                << " s in " << r.wall_time_s << " s wall (real-time factor "
                << (r.wall_time_s > 0 ? r.simulated_time_s / r.wall_time_s : 0.0) << ")\n";
    }
    if (thresholds) {
      std::vector<std::string> ran;
      for (const auto& [name, cycles] : r.reported_cycles) ran.push_back(name);
      if (experiment::check_and_print_thresholds(*thresholds, r.case_name, r.rows, ran, std::cout) > 0)
        return armbench::app::kExitThresholdExceeded;
    }
    return render_status;
  };
}

}  // namespace

namespace armbench::app {
std::function<int()> add_run_command(CLI::App& root) { return setup_run(root); }
}  // namespace armbench::app
