// The evaluator and the search on a small problem: penalised evaluations never yield NaN, the
// search is the same on 1 and 2 threads, and a resumed search ends where the first one did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "identify/evaluation_cache.hpp"
#include "identify/evaluator.hpp"
#include "identify/parameter_space.hpp"
#include "identify/search.hpp"
#include "identify_fixtures.hpp"

namespace {
using namespace armbench;
using namespace armbench::identify::testing;

// Case 1, PID, one cycle; the target: J3's RMS error 0.05 deg (a made-up published number).
identify::IdentifySpec small_spec(const std::filesystem::path& dir, const std::string& parameters,
                                  const std::string& optimizer = "{design: 4, starts: 1, local_evaluations: 6}") {
  write_text(dir / "case1.yaml", case_text("case1"));
  write_text(dir / "spec.yaml", "parameters:\n" + parameters +
                                    "experiments:\n"
                                    "  - {name: c1, case: case1.yaml, controller: pid, cycles: 1}\n"
                                    "targets:\n"
                                    "  - {kind: metric, experiment: c1, channel: J3, metric: rms_error, value: 0.05}\n"
                                    "optimizer: " +
                                    optimizer + "\n");
  return identify::load_identify_spec(dir / "spec.yaml");
}

const char* kInertiaAndResistance =
    "  - {keys: [plant.actuators.J3.motor.rotor_inertia], bounds: [1.0e-5, 3.0e-5], scale: log}\n"
    "  - {keys: [plant.actuators.J3.motor.resistance], bounds: [2.0, 4.0]}\n";

identify::SearchResult run_search(const identify::IdentifySpec& spec, int threads, identify::EvaluationCache& cache) {
  const identify::Evaluator ev(spec);
  const identify::ParameterSpace space(spec.parameters);
  identify::SearchProblem p;
  p.dimensions = space.continuous();
  p.combinations = space.combinations();
  p.start_x = space.start_x();
  p.objective = [&](std::size_t c, const std::vector<double>& x) { return ev.evaluate(space.values(c, x)).objective; };
  return identify::search(p, spec.optimizer, threads, cache, [](const std::string&) {});
}

TEST(IdentifyEvaluator, RejectedOrFailingCandidatesArePenalisedNotNaN) {
  const auto dir = scratch("eval_penalty");
  const auto spec =
      small_spec(dir,
                 "  - {keys: [plant.actuators.J3.friction.motor.coulomb], bounds: [0.001, 0.02]}\n"
                 "  - {keys: [plant.physics_dt], bounds: [0.0001, 0.01]}\n"
                 "  - {keys: [plant.actuators.J3.transmission.stiffness], bounds: [100, 1.0e9], scale: log}\n"
                 "  - {keys: [plant.actuators.J3.transmission.damping], bounds: [0, 1.0e9]}\n");
  const identify::Evaluator ev(spec);
  const auto nominal = ev.evaluate({0.011, 5e-4, 5000.0, 20.0});
  EXPECT_TRUE(nominal.valid) << nominal.failure;
  EXPECT_TRUE(std::isfinite(nominal.objective));
  // Coulomb above break-away: the schema's rule rejects the candidate.
  const auto rule = ev.evaluate({0.02, 5e-4, 5000.0, 20.0});
  EXPECT_FALSE(rule.valid);
  EXPECT_EQ(rule.objective, identify::kPenalty);
  EXPECT_NE(rule.failure.find("breakaway"), std::string::npos) << rule.failure;
  // Extreme candidates (a 10 ms physics step, an absurdly stiff or damped transmission): whatever
  // the simulation does with them, the objective is a finite number no larger than the penalty.
  // (None of these made the plant produce a NaN; a NaN or a throw would be penalised the same way.)
  for (const std::vector<double>& v :
       {std::vector<double>{0.011, 0.01, 5000.0, 20.0}, {0.011, 5e-4, 1e9, 20.0}, {0.011, 5e-4, 5000.0, 1e9}}) {
    const auto e = ev.evaluate(v);
    EXPECT_TRUE(std::isfinite(e.objective)) << e.failure;
    EXPECT_LE(e.objective, identify::kPenalty);
  }
}

// The same search on 1 and on 2 threads; every evaluated point, its phase and objective must agree.
std::pair<identify::SearchResult, identify::SearchResult> search_on_one_and_two_threads(
    const std::filesystem::path& dir, const identify::IdentifySpec& spec) {
  identify::EvaluationCache c1(dir / "one.checkpoint", spec.text), c2(dir / "two.checkpoint", spec.text);
  auto one = run_search(spec, 1, c1);
  auto two = run_search(spec, 2, c2);
  EXPECT_EQ(one.history.size(), two.history.size());
  for (std::size_t i = 0; i < std::min(one.history.size(), two.history.size()); ++i) {
    EXPECT_EQ(one.history[i].x, two.history[i].x) << i;
    EXPECT_EQ(one.history[i].phase, two.history[i].phase) << i;
    EXPECT_EQ(one.history[i].objective, two.history[i].objective) << i;
  }
  EXPECT_EQ(one.best_x, two.best_x);
  EXPECT_EQ(one.best_objective, two.best_objective);
  return {std::move(one), std::move(two)};
}

TEST(IdentifySearch, SameResultOnOneAndTwoThreads) {
  const auto dir = scratch("search_threads");
  const auto spec = small_spec(dir, kInertiaAndResistance);
  const auto [one, two] = search_on_one_and_two_threads(dir, spec);
  EXPECT_LT(one.best_objective, one.history.front().objective);  // it improved on the starting model
}

TEST(IdentifySearch, NloptGlobalPhaseIsTheSameOnOneAndTwoThreads) {
  // Two combinations run their CRS2 side by side on two threads: NLopt's generator is seeded per
  // task, so each run must be the one it is alone.
  const auto dir = scratch("search_crs2");
  const auto spec = small_spec(dir,
                               std::string(kInertiaAndResistance) +
                                   "  - {keys: [plant.actuators.J3.amplifier.mode], choices: [voltage, velocity]}\n",
                               "{global: crs2, design: 34, starts: 1, local_evaluations: 4}");
  const auto [one, two] = search_on_one_and_two_threads(dir, spec);
  EXPECT_EQ(one.history.front().phase, "global crs2");
}

TEST(IdentifySearch, ResumedFromTheCheckpointEndsAtTheSamePoint) {
  const auto dir = scratch("search_resume");
  const auto spec = small_spec(dir, kInertiaAndResistance);
  identify::EvaluationCache first(dir / "id.checkpoint", spec.text);
  const auto a = run_search(spec, 2, first);
  ASSERT_TRUE(std::filesystem::exists(dir / "id.checkpoint"));
  identify::EvaluationCache resumed(dir / "id.checkpoint", spec.text);
  EXPECT_EQ(resumed.load(), first.size());
  const auto b = run_search(spec, 2, resumed);
  EXPECT_EQ(b.from_checkpoint, b.evaluations);  // nothing simulated again
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best_objective, b.best_objective);
  // A checkpoint of another spec is not used.
  identify::EvaluationCache other(dir / "id.checkpoint", spec.text + "# changed\n");
  EXPECT_EQ(other.load(), 0u);
}

}  // namespace
