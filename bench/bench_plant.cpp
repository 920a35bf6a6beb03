// bench_plant: the cost of the actuator layer. One full RobotPlant step (six drive trains with
// backlash, stick-slip motor friction, joint friction motors, encoders) against a bare btMultiBody
// step of the same model (same limits, same colliders, no drives, no friction constraints, Bullet's
// default 10 solver iterations), in the same run. The ratio of the two is the number to report.
//
// Run: build/<preset>/bench/bench_plant --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"
#include "plant/multibody_world.hpp"
#include "plant/robot_plant.hpp"

namespace {
using namespace armbench;

const model::RobotModel& rvm1() {
  static const model::RobotModel m = model::load_urdf(ARMBENCH_MODELS_SOURCE_DIR "/rvm1_slide.urdf");
  return m;
}
const model::ActuatorSet& actuators() {
  static const model::ActuatorSet a = model::load_actuators(ARMBENCH_MODELS_SOURCE_DIR "/rvm1_slide.actuators.yaml");
  return a;
}
const std::array<double, 6> kHome{0, 0, 20, -30, 10, 0};  // mm, deg

// A gentle voltage pattern so the drives are working (not stuck) throughout.
void drive(plant::RobotPlant& p, std::size_t k) {
  const double v = 2.0 * std::sin(1e-3 * static_cast<double>(k));
  p.set_voltage(std::array<double, 6>{v, v, -v, v, -v, v});
}

void plant_loop(benchmark::State& state, const plant::PlantOptions& o) {
  plant::RobotPlant p(rvm1(), actuators(), o);
  p.reset(kHome);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k % 10 == 0) drive(p, k);
    p.step();
    ++k;
    if (k % 20000 == 0) p.reset(kHome);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PlantStepFull(benchmark::State& state) { plant_loop(state, plant::PlantOptions{}); }
BENCHMARK(BM_PlantStepFull);

void BM_PlantStepNoFriction(benchmark::State& state) {
  plant::PlantOptions o;
  o.friction = false;
  plant_loop(state, o);
}
BENCHMARK(BM_PlantStepNoFriction);

void BM_PlantStepExactJointStiction(benchmark::State& state) {
  // The optional constraint-based joint stiction (6 velocity-motor rows, 100 solver iterations).
  plant::PlantOptions o;
  o.exact_joint_stiction = true;
  plant_loop(state, o);
}
BENCHMARK(BM_PlantStepExactJointStiction);

void BM_BareMultibodyStep(benchmark::State& state) {
  plant::MultibodyOptions o;  // limits + colliders, no friction motors, 10 iterations
  o.gravity = false;  // nothing holds the bare arm: without gravity it stays off its stops (limit rows inactive)
  plant::MultibodyWorld w(rvm1(), o);
  const std::array<double, 6> q{0, 0, 0.349, -0.524, 0.175, 0}, qd{0.01, 0.01, 0.01, 0.01, 0.01, 0.01};
  w.set_state(q, qd);
  std::size_t k = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kNumJoints; ++i) w.add_joint_torque(i, 0.0);
    w.step(5e-4);
    ++k;
    if (k % 2000 == 0) w.set_state(q, qd);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareMultibodyStep);

}  // namespace

BENCHMARK_MAIN();
