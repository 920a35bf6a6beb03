// `armbench readings --out DIR`: every candidate reading of the paper (docs/readings.md) on Case 1,
// with the network-health figures of the readings protocol (src/experiment/readings_runner.hpp).
#include <iostream>

#include <memory>

#include "app/command_registry.hpp"
#include "app/set_option.hpp"

#include "experiment/readings_runner.hpp"

namespace {

using namespace armbench;

struct ReadingsArgs {
  std::string file = "experiments/readings.yaml", out;
  std::vector<std::string> sets;  ///< --set KEY=VALUE
  int jobs = 2;
  bool quiet = false, force = false;
};

std::function<int()> setup_readings(CLI::App& root) {
  auto args = std::make_shared<ReadingsArgs>();
  CLI::App* cmd = root.add_subcommand(
      "readings", "Run every candidate reading of the paper on Case 1 and write the comparison (docs/readings.md)");
  cmd->footer(armbench::app::kExitCodeFooter);
  cmd->add_option("--out", args->out,
                  "new output directory, published when every run succeeded (an existing one only with --force, "
                  "and only a previous readings output)")
      ->required();
  cmd->add_flag("--force", args->force, "replace --out when it holds a previous armbench readings output");
  cmd->add_option("--readings", args->file, "readings YAML (default experiments/readings.yaml)");
  cmd->add_option("--jobs", args->jobs, "candidate runs in parallel (default 2)")->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr");
  armbench::app::add_set_option(cmd, args->sets);
  return [args]() -> int {
    experiment::ReadingsOptions o;
    o.file = args->file;
    o.out = args->out;
    o.jobs = args->jobs;
    o.quiet = args->quiet;
    o.force = args->force;
    o.overrides = experiment::parse_overrides(args->sets);
    const std::size_t n = experiment::run_readings(o);
    if (!args->quiet) std::cerr << "[readings] wrote " << n << " rows to " << args->out << "\n";
    return 0;
  };
}

}  // namespace

namespace armbench::app {
std::function<int()> add_readings_command(CLI::App& root) { return setup_readings(root); }
}  // namespace armbench::app
