#pragma once
// `armbench identify SPEC.yaml --out DIR`: fits the plant's uncertain parameters to recorded runs
// or published metrics (README.md in this folder).
//
// Inputs : IdentifyOptions (the spec, the output directory, a thread-count override, progress).
// Work   : the spec is read and checked completely before anything runs (identify_spec.hpp);
//          the starting model is evaluated, then the search (search.hpp) with a checkpoint
//          <out>.checkpoint after every generation (a killed identification run again with the
//          same spec and --out resumes from it), then the identified model is evaluated again
//          (the fitted series) and the sensitivity table computed (sensitivity.hpp).
// Output : DIR (report.hpp), replaced atomically when everything succeeded; the checkpoint is
//          then removed. Deterministic for a given spec, whatever the thread count.
#include <filesystem>
#include <string>

#include "experiment/overrides.hpp"

namespace armbench::identify {

struct IdentifyOptions {
  std::filesystem::path spec, out;
  experiment::Overrides overrides;  ///< --set (identify_spec.hpp: every experiment's case, the starting model)
  int threads = 0;                  ///< 0: the spec's optimizer.threads (0 there: every core)
  bool quiet = false;
  bool force = false;  ///< replace a previous identification in `out` (experiment/output_policy.hpp)
};

struct IdentifySummary {
  double objective_before = 0.0, objective_after = 0.0;
  std::size_t evaluations = 0, from_checkpoint = 0;
  double wall_s = 0.0;
  int threads = 1;
};

IdentifySummary run_identification(const IdentifyOptions& options);

struct ThroughputSummary {
  std::size_t evaluations = 0;
  double per_second_1 = 0.0, per_second_2 = 0.0;  ///< on 1 and on 2 threads, measured side by side
  /// Process CPU seconds per evaluation in each phase: equal when the threads do not serialize
  /// (on a machine whose cores are busy with other work the wall-clock scaling can be lower).
  double cpu_per_evaluation_1 = 0.0, cpu_per_evaluation_2 = 0.0;
};

/// Evaluates the same `evaluations` design points of the spec on 1 and then on 2 threads.
ThroughputSummary measure_throughput(const std::filesystem::path& spec, std::size_t evaluations,
                                     const experiment::Overrides& overrides = {});

}  // namespace armbench::identify
