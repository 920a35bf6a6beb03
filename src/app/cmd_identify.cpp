// `armbench identify SPEC.yaml --out DIR`: fits the plant's parameters to recorded runs or
// published metrics (src/identify). `--throughput N` instead measures evaluations per second on
// 1 and on 2 threads, side by side.
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/set_option.hpp"

#include "experiment/cli_support.hpp"
#include "identify/identification.hpp"
#include "identify/report.hpp"

namespace {

using namespace armbench;

struct IdentifyArgs {
  std::string spec, out;
  std::vector<std::string> sets;  ///< --set KEY=VALUE
  int threads = 0;
  int throughput = 0;
  bool quiet = false, force = false;
};

std::function<int()> setup_identify(CLI::App& root) {
  auto args = std::make_shared<IdentifyArgs>();
  CLI::App* cmd = root.add_subcommand(
      "identify", "Fit the plant's uncertain parameters to recorded runs or published metrics (identify spec YAML)");
  cmd->footer(armbench::app::kExitCodeFooter);
  cmd->add_option("spec", args->spec, "identification spec, e.g. experiments/identify/j3_inertia.yaml")->required();
  cmd->add_option("--out", args->out,
                  "new output directory, published when the identification succeeds (an existing one only with "
                  "--force, and only a previous identification)");
  cmd->add_flag("--force", args->force, "replace --out when it holds a previous armbench identification");
  cmd->add_option("--threads", args->threads, "evaluation threads (default: the spec's, else every core)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--throughput", args->throughput,
                  "measure evaluations per second of N design points on 1 and on 2 threads; fits nothing")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr");
  armbench::app::add_set_option(cmd, args->sets)
      ->description(
          "KEY=VALUE, repeatable: override a key of every experiment's case (seed, controllers.pid.pid.kp, "
          "plant.friction) or of the starting model (plant.actuators.J3.motor.kt); validated like the files");
  return [args]() -> int {
    const experiment::Overrides overrides = experiment::parse_overrides(args->sets);
    if (args->throughput > 0) {
      const auto t = identify::measure_throughput(args->spec, static_cast<std::size_t>(args->throughput), overrides);
      std::cout << "evaluations: " << t.evaluations << "\n1 thread: " << identify::fmt(t.per_second_1)
                << " eval/s\n2 threads: " << identify::fmt(t.per_second_2)
                << " eval/s\nscaling: " << identify::fmt(t.per_second_2 / t.per_second_1)
                << "x\nCPU per evaluation: " << identify::fmt(t.cpu_per_evaluation_1) << " s on 1 thread, "
                << identify::fmt(t.cpu_per_evaluation_2) << " s on 2 threads\n";
      return 0;
    }
    if (args->out.empty()) throw experiment::UsageError("identify: --out is required (unless --throughput)");
    identify::IdentifyOptions o;
    o.spec = args->spec;
    o.out = args->out;
    o.threads = args->threads;
    o.overrides = overrides;
    o.quiet = args->quiet;
    o.force = args->force;
    const identify::IdentifySummary s = identify::run_identification(o);
    if (!args->quiet)
      std::cerr << "[identify] wrote " << args->out << ": objective " << identify::fmt(s.objective_before) << " -> "
                << identify::fmt(s.objective_after) << ", " << s.evaluations << " evaluations (" << s.from_checkpoint
                << " from the cache) in " << identify::fmt(s.wall_s) << " s on " << s.threads << " threads\n";
    return 0;
  };
}

}  // namespace

namespace armbench::app {
std::function<int()> add_identify_command(CLI::App& root) { return setup_identify(root); }
}  // namespace armbench::app
