#pragma once
// The search for the best parameters: every combination of the discrete choices, each with a
// global phase and a local phase, objective evaluations on `threads` threads.
//
//   global: the starting model's point plus design - 1 Latin-hypercube points in [0, 1]^n (seeded
//           std::mt19937_64, the same points for every combination), evaluated as one parallel
//           batch (a "generation"); checkpoint. Or (global: crs2 | isres) NLopt's GN_CRS2_LM / GN_ISRES
//           from the starting point with `design` evaluations (CRS2 first draws 10 (n + 1) points),
//           one sequential run per combination, the combinations in parallel.
//   local : from the `starts` best design points of each combination, a bounded derivative-free
//           NLopt method (BOBYQA by default; Sbplx, Nelder-Mead, COBYLA), at most
//           local_evaluations each; the (combination, start) runs are independent tasks on the
//           threads; checkpoint after every n + 1 new evaluations (a generation of the local model).
// Deterministic for a given spec and seed, whatever the thread count: every task is sequential and
// deterministic, results are collected in task order, ties go to the earlier point.
//
// Inputs : the objective f(combination, x) (thread-safe), the space's sizes, OptimizerSpec, the
//          cache (checkpoint), a progress callback (one line of text).
// Output : SearchResult: the best point, the best objective of every combination, the history.
#include <functional>
#include <string>
#include <vector>

#include "identify/evaluation_cache.hpp"
#include "identify/identify_spec.hpp"

namespace armbench::identify {

struct HistoryEntry {
  std::size_t combination = 0;
  std::string phase;  ///< "design", "local <start>"
  std::vector<double> x;
  double objective = 0.0;
};

struct SearchResult {
  std::size_t best_combination = 0;
  std::vector<double> best_x;
  double best_objective = 0.0;
  std::vector<double> combination_best;
  std::vector<HistoryEntry> history;  ///< design batch in order, then each local task in order
  std::size_t evaluations = 0, from_checkpoint = 0;
  double wall_s = 0.0;
};

struct SearchProblem {
  std::size_t dimensions = 0;
  std::size_t combinations = 1;
  std::vector<double> start_x;
  std::function<double(std::size_t combination, const std::vector<double>& x)> objective;
};

SearchResult search(const SearchProblem& problem, const OptimizerSpec& options, int threads, EvaluationCache& cache,
                    const std::function<void(const std::string&)>& progress);

/// Runs f(0) .. f(n - 1) on `threads` threads (each index once, any order).
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f);

/// Latin-hypercube points in [0, 1]^dimensions (seeded, deterministic).
std::vector<std::vector<double>> latin_hypercube(std::size_t points, std::size_t dimensions, std::uint64_t seed);

}  // namespace armbench::identify
