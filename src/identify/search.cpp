// The global + local search (see search.hpp).
#include "identify/search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <nlopt.hpp>
#include <numeric>
#include <random>
#include <thread>

namespace armbench::identify {
namespace {

using Clock = std::chrono::steady_clock;

// Counts evaluations, reports at most every two seconds, checkpoints every `generation` new ones.
class Tracker {
 public:
  Tracker(std::size_t planned, std::size_t generation, EvaluationCache& cache,
          const std::function<void(const std::string&)>& progress)
      : planned_(planned), generation_(std::max<std::size_t>(generation, 1)), cache_(cache), progress_(progress) {}

  double evaluate(const SearchProblem& p, std::size_t combination, const std::vector<double>& x) {
    if (const auto hit = cache_.find(combination, x)) {
      note(*hit, true);
      return *hit;
    }
    const double f = p.objective(combination, x);
    cache_.insert(combination, x, f);
    note(f, false);
    if (++since_save_ % generation_ == 0) cache_.save();
    return f;
  }
  void report(bool force) {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    if (!force && now - last_report_ < std::chrono::seconds(2)) return;
    last_report_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::size_t computed = done_ - cached_;
    const double rate = elapsed > 0 ? static_cast<double>(computed) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(planned_ > done_ ? planned_ - done_ : 0) / rate : 0.0;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "[identify] %zu/%zu evaluations (%zu from the cache), best %.6g, %.1f eval/s, ETA %.0f s",
                  static_cast<std::size_t>(done_), planned_, static_cast<std::size_t>(cached_), best_, rate, eta);
    progress_(buf);
  }
  std::size_t done() const { return done_; }
  std::size_t cached() const { return cached_; }

 private:
  void note(double f, bool cached) {
    ++done_;
    if (cached) ++cached_;
    {
      std::lock_guard lock(best_mutex_);
      best_ = std::min(best_, f);
    }
    report(false);
  }
  std::size_t planned_, generation_;
  EvaluationCache& cache_;
  const std::function<void(const std::string&)>& progress_;
  std::atomic<std::size_t> done_{0}, cached_{0}, since_save_{0};
  std::mutex mutex_, best_mutex_;
  double best_ = INFINITY;
  Clock::time_point start_ = Clock::now(), last_report_ = Clock::now();
};

nlopt::algorithm local_algorithm(const std::string& name, std::size_t n) {
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  return n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX;  // BOBYQA's quadratic model needs two variables
}

struct LocalTask {
  std::size_t combination = 0;
  std::vector<double> x0;
  std::string phase;
  std::vector<HistoryEntry> history;
};

struct LocalContext {
  const SearchProblem* problem;
  Tracker* tracker;
  LocalTask* task;
};

double local_objective(unsigned n, const double* x, double*, void* data) {
  auto& c = *static_cast<LocalContext*>(data);
  std::vector<double> point(x, x + n);
  for (double& v : point) v = std::clamp(v, 0.0, 1.0);  // NLopt may step a rounding outside the box
  const double f = c.tracker->evaluate(*c.problem, c.task->combination, point);
  c.task->history.push_back({c.task->combination, c.task->phase, point, f});
  return f;
}

void run_local(const SearchProblem& p, const OptimizerSpec& o, Tracker& tracker, LocalTask& task) {
  const std::size_t n = p.dimensions;
  nlopt::opt opt(local_algorithm(o.local, n), static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_xtol_abs(o.xtol);
  opt.set_maxeval(o.local_evaluations);
  std::vector<double> step(n);
  // BOBYQA wants x0 +- step inside the box where it can; never a step below a quarter of `step`.
  for (std::size_t i = 0; i < n; ++i)
    step[i] = std::max(std::min({o.step, task.x0[i], 1.0 - task.x0[i]}), 0.25 * o.step);
  opt.set_initial_step(step);
  LocalContext context{&p, &tracker, &task};
  opt.set_min_objective(local_objective, &context);
  std::vector<double> x = task.x0;
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // nlopt::roundoff_limited and friends: the points evaluated so far stand (the history keeps them).
  }
}

// NLopt's global methods draw from its own generator; it is seeded in the thread that runs the
// task, right before, so each combination's run is the same whatever else runs beside it (NLopt
// keeps that generator per thread: the thread-count test checks it).
void run_global(const SearchProblem& p, const OptimizerSpec& o, Tracker& tracker, LocalTask& task) {
  const std::size_t n = p.dimensions;
  nlopt::opt opt(o.global == "isres" ? nlopt::GN_ISRES : nlopt::GN_CRS2_LM, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(o.design);
  LocalContext context{&p, &tracker, &task};
  opt.set_min_objective(local_objective, &context);
  nlopt::srand(o.seed + task.combination);
  std::vector<double> x = task.x0;
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // as in run_local: the points evaluated so far stand
  }
}

// The global phase: every combination's points in combination order (design: one parallel batch).
std::vector<HistoryEntry> global_phase(const SearchProblem& p, const OptimizerSpec& o, int threads, Tracker& tracker,
                                       std::size_t design) {
  if (o.global != "design" && p.dimensions > 0) {
    std::vector<LocalTask> tasks;
    for (std::size_t c = 0; c < p.combinations; ++c) tasks.push_back({c, p.start_x, "global " + o.global, {}});
    parallel_for(tasks.size(), threads, [&](std::size_t i) { run_global(p, o, tracker, tasks[i]); });
    std::vector<HistoryEntry> all;
    for (LocalTask& t : tasks) all.insert(all.end(), t.history.begin(), t.history.end());
    return all;
  }
  std::vector<std::vector<double>> points = {p.start_x};
  if (design > 1)
    for (auto& x : latin_hypercube(design - 1, p.dimensions, o.seed)) points.push_back(std::move(x));
  std::vector<HistoryEntry> batch(p.combinations * points.size());
  parallel_for(batch.size(), threads, [&](std::size_t i) {
    const std::size_t c = i / points.size();
    const std::vector<double>& x = points[i % points.size()];
    batch[i] = {c, "design", x, tracker.evaluate(p, c, x)};
  });
  return batch;
}

// The `starts` best distinct design points of one combination (ties: the earlier point).
std::vector<std::vector<double>> best_points(const std::vector<HistoryEntry>& design, std::size_t combination,
                                             std::size_t starts) {
  std::vector<const HistoryEntry*> mine;
  for (const HistoryEntry& h : design)
    if (h.combination == combination) mine.push_back(&h);
  std::stable_sort(mine.begin(), mine.end(),
                   [](const HistoryEntry* a, const HistoryEntry* b) { return a->objective < b->objective; });
  std::vector<std::vector<double>> out;
  for (const HistoryEntry* h : mine)
    if (out.size() < starts && std::find(out.begin(), out.end(), h->x) == out.end()) out.push_back(h->x);
  return out;
}

}  // namespace

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) f(i);
  };
  const int t = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  if (t == 1) return worker();
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(t));
  for (int i = 0; i < t; ++i) pool.emplace_back(worker);
  for (std::thread& th : pool) th.join();
}

std::vector<std::vector<double>> latin_hypercube(std::size_t points, std::size_t dimensions, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> out(points, std::vector<double>(dimensions));
  std::vector<std::size_t> strata(points);
  for (std::size_t d = 0; d < dimensions; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    for (std::size_t i = points; i > 1; --i) std::swap(strata[i - 1], strata[rng() % i]);  // Fisher-Yates
    for (std::size_t i = 0; i < points; ++i) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      out[i][d] = (static_cast<double>(strata[i]) + u) / static_cast<double>(points);
    }
  }
  return out;
}

SearchResult search(const SearchProblem& p, const OptimizerSpec& o, int threads, EvaluationCache& cache,
                    const std::function<void(const std::string&)>& progress) {
  const auto t0 = Clock::now();
  const std::size_t design = p.dimensions == 0 ? 1 : static_cast<std::size_t>(o.design);
  const std::size_t starts = p.dimensions == 0 ? 0 : static_cast<std::size_t>(o.starts);
  const std::size_t planned = p.combinations * (design + starts * static_cast<std::size_t>(o.local_evaluations));
  Tracker tracker(planned, p.dimensions + 1, cache, progress);

  // Global phase: the starting point first.
  std::vector<HistoryEntry> batch = global_phase(p, o, threads, tracker, design);
  cache.save();
  tracker.report(true);

  // Local phase: (combination, start) tasks.
  std::vector<LocalTask> tasks;
  for (std::size_t c = 0; c < p.combinations && starts > 0; ++c) {
    std::size_t s = 0;
    for (auto& x0 : best_points(batch, c, starts)) tasks.push_back({c, x0, "local " + std::to_string(++s), {}});
  }
  parallel_for(tasks.size(), threads, [&](std::size_t i) { run_local(p, o, tracker, tasks[i]); });
  cache.save();
  tracker.report(true);

  SearchResult r;
  r.history = std::move(batch);
  for (LocalTask& t : tasks) r.history.insert(r.history.end(), t.history.begin(), t.history.end());
  r.combination_best.assign(p.combinations, INFINITY);
  r.best_objective = INFINITY;
  for (const HistoryEntry& h : r.history) {
    r.combination_best[h.combination] = std::min(r.combination_best[h.combination], h.objective);
    if (h.objective < r.best_objective) {
      r.best_objective = h.objective;
      r.best_combination = h.combination;
      r.best_x = h.x;
    }
  }
  r.evaluations = tracker.done();
  r.from_checkpoint = tracker.cached();
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace armbench::identify
