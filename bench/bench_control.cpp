// Benchmarks of the controller core (run: build/<dir>/bench/bench_control).
//   BM_ControllerUpdate/<kind>: one full update() of the 6-joint controller (5 paper joints +
//     J6 PID) on a moving input stream; sfrbfnc includes FLC + SOFC + 40-neuron RBFN + LM.
//   BM_ControllerUpdate_CaseReadings: the same sfrbfnc update under the case files' network readings
//     (docs/readings.md: SI inputs, LM on the output weights only, mu >= 0.01, fuzzy residual).
//   BM_LmStep_*: the same LM step for the 10-40-5 RBFN (640 parameters, 5 residuals) in three
//     forms side by side: the network's structured push-through step (what update() runs), the
//     dense push-through J^T (J J^T + mu I)^-1 v, and the textbook (J^T J + mu I)^-1 J^T v.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "control/controller_factory.hpp"
#include "control/networks/lm_step.hpp"
#include "control/networks/rbf_network.hpp"

using namespace armbench::control;

namespace {

void stream_sample(std::int64_t k, std::array<double, 6>& r, std::array<double, 6>& y) {
  for (int i = 0; i < 6; ++i) {
    const double t = 0.005 * static_cast<double>(k);
    r[i] = 20.0 * std::sin(0.7 * t + i) + 5.0 * i;
    y[i] = r[i] - 0.05 * std::sin(3.1 * t + 2 * i);
  }
}

ControllerConfig bench_config(ControllerKind kind) {
  ControllerConfig cfg;
  cfg.kind = kind;
  cfg.rbfn.input_scale = {0.1, 100.0};  // Gaussians active (raw inputs would make them vanish)
  cfg.rbfn.initial_centre_spread = 10.0;
  return cfg;
}

void BM_ControllerUpdate(benchmark::State& state) {
  const auto kind = static_cast<ControllerKind>(state.range(0));
  auto c = make_controller(bench_config(kind));
  std::array<double, 6> r{}, y{}, u{};
  std::int64_t k = 0;
  for (auto _ : state) {
    stream_sample(k, r, y);
    c->update(k, r, y, u);
    benchmark::DoNotOptimize(u.data());
    ++k;
  }
  state.SetLabel(std::string(to_string(kind)));
}
void BM_ControllerUpdate_CaseReadings(benchmark::State& state) {
  ControllerConfig cfg;
  cfg.kind = ControllerKind::Sfrbfnc;
  cfg.rbfn.input_units = RbfnInputUnits::Si;
  cfg.rbfn.residual = RbfnResidual::Fuzzy;
  cfg.rbfn.train = RbfnTrain::Weights;
  cfg.rbfn.mu_min = 0.01;
  auto c = make_controller(cfg);
  std::array<double, 6> r{}, y{}, u{};
  std::int64_t k = 0;
  for (auto _ : state) {
    stream_sample(k, r, y);
    c->update(k, r, y, u);
    benchmark::DoNotOptimize(u.data());
    ++k;
  }
}
BENCHMARK(BM_ControllerUpdate_CaseReadings);

BENCHMARK(BM_ControllerUpdate)
    ->Arg(static_cast<int>(ControllerKind::Sfrbfnc))
    ->Arg(static_cast<int>(ControllerKind::Sofc))
    ->Arg(static_cast<int>(ControllerKind::Flc))
    ->Arg(static_cast<int>(ControllerKind::Pid))
    ->Arg(static_cast<int>(ControllerKind::Hfnc));

struct LmProblem {
  NetworkState learned;
  RbfNetwork net{10, 5,
                 [] {
                   RbfnParams p;
                   p.initial_centre = 0.0;
                   p.initial_centre_spread = 1.0;
                   p.initial_width = 1.0;
                   return p;
                 }(),
                 learned};
  std::vector<double> x = {0.1, -0.3, 0.5, 0.2, -0.1, 0.4, 0.0, -0.2, 0.3, 0.1};
  Eigen::VectorXd e = Eigen::VectorXd::Constant(5, 0.01);
  Eigen::MatrixXd J;  // dv/dtheta = -G
  LmProblem() { J = -net.output_jacobian(x); }
};

void BM_LmStep_StructuredPushThrough(benchmark::State& state) {
  LmProblem p;
  SmallMatrix A(5, 5);
  for (auto _ : state) {
    p.net.evaluate(p.x);
    p.net.gram(1.0, A);
    SmallMatrix S = A;
    S.diagonal().array() += 0.01;
    const SmallVector y = S.llt().solve(SmallVector(p.e));
    benchmark::DoNotOptimize(p.net.propose(1.0, y));  // candidate = theta + G^T y (not accepted)
  }
}
BENCHMARK(BM_LmStep_StructuredPushThrough);

void BM_LmStep_DensePushThrough(benchmark::State& state) {
  LmProblem p;
  for (auto _ : state) {
    Eigen::VectorXd dx = lm_step_push_through(p.J, p.e, 0.01);
    benchmark::DoNotOptimize(dx.data());
  }
}
BENCHMARK(BM_LmStep_DensePushThrough);

void BM_LmStep_Textbook640(benchmark::State& state) {
  LmProblem p;
  for (auto _ : state) {
    Eigen::VectorXd dx = lm_step_textbook(p.J, p.e, 0.01);
    benchmark::DoNotOptimize(dx.data());
  }
}
BENCHMARK(BM_LmStep_Textbook640)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
