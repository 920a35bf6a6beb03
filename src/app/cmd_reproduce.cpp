// `armbench reproduce --out results`: the paper's Cases 1-3 in order (src/experiment).
#include <iostream>

#include "app/case_pictures.hpp"
#include "app/cli_validators.hpp"
#include "app/command_registry.hpp"
#include "app/set_option.hpp"

#include <cstdio>
#include <memory>

#include "experiment/case_config.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/reproduction.hpp"
#include "experiment/staging_dir.hpp"
#include "experiment/thresholds.hpp"
#include "model/robot_model.hpp"

namespace {

using namespace armbench;

struct ReproduceArgs {
  std::string out = "results", experiments = "experiments", write_thresholds, check_thresholds, actuators;
  std::vector<std::string> sets;  ///< --set KEY=VALUE, applied to every case
  double margin = 1.5, floor = 1e-3;
  bool quiet = false, no_render = false, force = false;
  int jobs = 2;
};

// The summary on stdout: simulated and wall time per case, then each claim's verdict.
void print_summary(const experiment::ReproduceResult& r, int jobs) {
  char line[256];
  std::snprintf(line, sizeof line,
                "reproduce: %zu cases, %.1f s simulated in %.2f s wall (real-time factor %.1f), %d jobs\n",
                r.cases.size(), r.simulated_time_s, r.wall_time_s,
                r.wall_time_s > 0 ? r.simulated_time_s / r.wall_time_s : 0.0, jobs);
  std::cout << line;
  for (const auto& c : r.cases) {
    std::snprintf(line, sizeof line, "  %s: %.1f s simulated in %.2f s wall (real-time factor %.1f) -> %s\n",
                  c.case_name.c_str(), c.simulated_time_s, c.wall_time_s,
                  c.wall_time_s > 0 ? c.simulated_time_s / c.wall_time_s : 0.0, c.dir.string().c_str());
    std::cout << line;
  }
  for (const auto& c : r.report.claims) {
    std::cout << "claim " << c.id << ": " << (c.evaluated ? (c.holds ? "holds" : "does not hold") : "not evaluated")
              << " (" << c.numbers << ")\n";
  }
}

// Every case's pictures; a failed rendering keeps every number but is not a success.
int render_cases(const experiment::ReproduceResult& r, const ReproduceArgs& a) {
  int status = 0;
  for (const auto& c : r.cases) {
    const int rc = armbench::app::render_case_pictures(std::filesystem::path(a.experiments) / (c.case_name + ".yaml"),
                                                       c.dir, c.case_name, !a.quiet);
    if (rc != 0) status = rc;
  }
  return status;
}

void write_thresholds(const experiment::ReproduceResult& r, const ReproduceArgs& a) {
  std::vector<experiment::CaseMetrics> cm;
  for (const auto& c : r.cases) cm.push_back({c.case_name, c.rows, c.reported_cycles});
  experiment::write_file_atomically(a.write_thresholds, experiment::make_thresholds_yaml(cm, a.margin, a.floor));
  std::cout << "wrote " << a.write_thresholds << "\n";
}

// The bounds table on stdout; the number of bounds exceeded.
int check_thresholds(const experiment::Thresholds& thresholds, const experiment::ReproduceResult& r) {
  int failed = 0;
  for (const auto& c : r.cases) {
    std::vector<std::string> ran;
    for (const auto& [name, cycles] : c.reported_cycles) ran.push_back(name);
    failed += experiment::check_and_print_thresholds(thresholds, c.case_name, c.rows, ran, std::cout);
  }
  if (failed > 0) std::cout << "regression: " << failed << " bound(s) exceeded\n";
  return failed;
}

/// The --out policy (output_policy.hpp) with every case file and what it names as inputs.
void check_reproduce_out(const ReproduceArgs& a) {
  std::vector<std::filesystem::path> inputs = {a.experiments, a.check_thresholds};
  for (const char* name : experiment::kPaperCases) {
    const auto cfg = experiment::load_case(std::filesystem::path(a.experiments) / (std::string(name) + ".yaml"),
                                           experiment::parse_overrides(a.sets));
    for (const auto& p : experiment::case_input_paths(cfg, std::nullopt)) inputs.push_back(p);
  }
  experiment::check_output_target(a.out, experiment::OutputKind::reproduce, a.force, inputs);
}

int run_reproduce(const ReproduceArgs& a) {
  std::optional<experiment::Thresholds> thresholds;
  if (!a.check_thresholds.empty()) {
    thresholds = experiment::load_thresholds(a.check_thresholds);
    experiment::check_threshold_cases(*thresholds,
                                      {std::begin(experiment::kPaperCases), std::end(experiment::kPaperCases)});
  }
  check_reproduce_out(a);
  experiment::ReproduceOptions o;
  o.experiments_dir = a.experiments;
  o.out = a.out;
  o.quiet = a.quiet;
  o.jobs = a.jobs;
  o.argv = armbench::app::invocation_argv();
  if (!a.actuators.empty()) o.actuators = a.actuators;
  o.overrides = experiment::parse_overrides(a.sets);
  int render_status = 0;                    // a failed rendering keeps every number but is not a success
  experiment::BeforePublish render_staged;  // the pictures go into the staged tree, before it is published
  if (!a.no_render)
    render_staged = [&](const experiment::ReproduceResult& staged) { render_status = render_cases(staged, a); };
  const experiment::ReproduceResult r = experiment::run_reproduction(o, render_staged);
  print_summary(r, a.jobs);
  if (!a.write_thresholds.empty()) write_thresholds(r, a);
  if (thresholds && check_thresholds(*thresholds, r) > 0) return armbench::app::kExitThresholdExceeded;
  return render_status;
}

std::function<int()> setup_reproduce(CLI::App& root) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = root.add_subcommand(
      "reproduce", "Run the paper's Cases 1-3 (2 and 3 from Case 1's learned state) and compare with the paper");
  cmd->footer(armbench::app::kExitCodeFooter);
  cmd->add_option("--out", a->out,
                  "new results directory (default results; an existing one only with --force, and only a "
                  "previous reproduction's)");
  cmd->add_flag("--force", a->force, "replace --out when it holds a previous armbench reproduction");
  cmd->add_option("--experiments", a->experiments, "directory with case1.yaml, case2.yaml, case3.yaml");
  cmd->add_option("--jobs", a->jobs, "controller runs in parallel (default 2)")
      ->check(armbench::app::plain_integer(1, 64));
  cmd->add_option("--actuators", a->actuators,
                  "drive-train model for every case instead of the cases' model.actuators, e.g. "
                  "models/rvm1_slide.identified.actuators.yaml");
  armbench::app::add_set_option(cmd, a->sets);
  cmd->add_flag("--quiet", a->quiet, "no progress on stderr");
  cmd->add_flag("--no-render", a->no_render, "skip the stills / frames / video");
  cmd->add_option("--check-thresholds", a->check_thresholds,
                  "thresholds YAML; exit 3 when a bound is exceeded (table on stdout)");
  cmd->add_option("--write-thresholds", a->write_thresholds,
                  "write a thresholds YAML from this run (bound = max(margin x value, floor))");
  cmd->add_option("--margin", a->margin, "margin for --write-thresholds (default 1.5)")->check(CLI::PositiveNumber);
  cmd->add_option("--floor", a->floor, "smallest bound for --write-thresholds, mm or deg (default 0.001)")
      ->check(CLI::NonNegativeNumber);
  return [a]() -> int { return run_reproduce(*a); };
}

}  // namespace

namespace armbench::app {
std::function<int()> add_reproduce_command(CLI::App& root) { return setup_reproduce(root); }
}  // namespace armbench::app
