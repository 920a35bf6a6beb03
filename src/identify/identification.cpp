// The identification driver (see identification.hpp).
#include "identify/identification.hpp"

#include <chrono>
#include <ctime>
#include <iostream>
#include <thread>

#include "experiment/output_policy.hpp"
#include "experiment/staging_dir.hpp"
#include "identify/evaluation_cache.hpp"
#include "identify/evaluator.hpp"
#include "identify/parameter_space.hpp"
#include "identify/report.hpp"
#include "identify/search.hpp"
#include "identify/sensitivity.hpp"

namespace armbench::identify {

namespace {

int thread_count(int option, int spec) {
  if (option > 0) return option;
  if (spec > 0) return spec;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// The --out policy (experiment/output_policy.hpp) with every file the spec reads as inputs.
void check_out(const IdentifyOptions& o, const IdentifySpec& spec) {
  std::vector<std::filesystem::path> inputs{spec.file, spec.actuators_file};
  for (const Experiment& e : spec.experiments) {
    inputs.insert(inputs.end(), {e.config.file, e.config.urdf, e.config.actuators});
    if (e.initial_state_file) inputs.push_back(*e.initial_state_file);
  }
  for (const Target& t : spec.targets)
    if (t.kind == TargetKind::TimeSeries) inputs.push_back(t.file);
  experiment::check_output_target(o.out, experiment::OutputKind::identify, o.force, inputs);
}

}  // namespace

IdentifySummary run_identification(const IdentifyOptions& o) {
  const IdentifySpec spec = load_identify_spec(o.spec, o.overrides);  // every input error surfaces here
  check_out(o, spec);
  const Evaluator evaluator(spec);
  const ParameterSpace space(spec.parameters);
  const int threads = thread_count(o.threads, spec.optimizer.threads);
  auto progress = [&](const std::string& line) {
    if (!o.quiet) std::cerr << line << std::endl;
  };
  experiment::StagingDir staging(o.out);

  ReportInputs in;
  in.spec = &spec;
  in.space = &space;
  in.evaluator = &evaluator;
  in.start_values = space.start_values();
  in.before = evaluator.evaluate(in.start_values, true);
  progress("[identify] starting model: objective " + fmt(in.before.objective) +
           (in.before.valid ? "" : " (penalised: " + in.before.failure + ")"));

  EvaluationCache cache(o.out.string() + ".checkpoint", spec.text);
  if (const std::size_t n = cache.load())
    progress("[identify] resuming: " + std::to_string(n) + " points from the checkpoint");
  SearchProblem problem;
  problem.dimensions = space.continuous();
  problem.combinations = space.combinations();
  problem.start_x = space.start_x();
  problem.objective = [&](std::size_t c, const std::vector<double>& x) {
    return evaluator.evaluate(space.values(c, x)).objective;
  };
  in.search = search(problem, spec.optimizer, threads, cache, progress);

  in.best_values = space.values(in.search.best_combination, in.search.best_x);
  in.after = evaluator.evaluate(in.best_values, true);
  in.sensitivity =
      sensitivity(evaluator, space, in.search.best_combination, in.search.best_x, spec.identifiability, threads);
  write_report(staging.path(), in);
  experiment::write_output_manifest(staging.path(), experiment::OutputKind::identify, "spec", spec.file);
  staging.commit();
  cache.remove_file();

  IdentifySummary s;
  s.objective_before = in.before.objective;
  s.objective_after = in.after.objective;
  s.evaluations = in.search.history.size();
  s.from_checkpoint = in.search.from_checkpoint;
  s.wall_s = in.search.wall_s;
  s.threads = threads;
  return s;
}

ThroughputSummary measure_throughput(const std::filesystem::path& spec_file, std::size_t evaluations,
                                     const experiment::Overrides& overrides) {
  const IdentifySpec spec = load_identify_spec(spec_file, overrides);
  const Evaluator evaluator(spec);
  const ParameterSpace space(spec.parameters);
  const auto points = latin_hypercube(evaluations, space.continuous(), spec.optimizer.seed);
  const double n = static_cast<double>(points.size());
  auto rate = [&](int threads, double& cpu_per_evaluation) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    parallel_for(points.size(), threads,
                 [&](std::size_t i) { evaluator.evaluate(space.values(i % space.combinations(), points[i])); });
    cpu_per_evaluation = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / n;
    return n / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  ThroughputSummary t;
  t.evaluations = evaluations;
  t.per_second_1 = rate(1, t.cpu_per_evaluation_1);
  t.per_second_2 = rate(2, t.cpu_per_evaluation_2);
  return t;
}

}  // namespace armbench::identify
