// One objective evaluation (see evaluator.hpp).
#include "identify/evaluator.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/config_error.hpp"
#include "common/input_file.hpp"
#include "control/controller_factory.hpp"
#include "experiment/learned_state.hpp"
#include "experiment/metrics.hpp"
#include "experiment/simulation_runner.hpp"
#include "plant/robot_plant.hpp"

namespace armbench::identify {
namespace {

bool finite_record(const experiment::CycleRecord& r) {
  for (std::size_t k = 0; k < r.size(); ++k)
    for (std::size_t j = 0; j < kNumJoints; ++j)
      if (!std::isfinite(r.measured[k][j]) || !std::isfinite(r.command[k][j])) return false;
  return true;
}

}  // namespace

Evaluator::Evaluator(const IdentifySpec& spec) : spec_(&spec) {
  const std::size_t n = spec.experiments.size();
  needed_.assign(n, false);
  for (const Target& t : spec.targets) needed_[t.experiment] = true;
  for (std::size_t i = n; i-- > 0;)
    if (needed_[i] && spec.experiments[i].chain_from >= 0)
      needed_[static_cast<std::size_t>(spec.experiments[i].chain_from)] = true;
  initial_state_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& f = spec.experiments[i].initial_state_file;
    if (!f) continue;
    initial_state_[i] = read_input_file(f->string(), experiment::kMaxLearnedStateBytes);  // regular, size-capped
  }
}

PlantValues Evaluator::plant_values(const std::vector<double>& values, std::size_t x) const {
  PlantValues v{spec_->start_actuators, spec_->experiments[x].config.plant};
  for (std::size_t p = 0; p < spec_->parameters.size(); ++p) {
    const FitParameter& f = spec_->parameters[p];
    for (std::size_t k = 0; k < f.keys.size(); ++k) {
      const double value = (f.proportional && k > 0) ? values[p] * f.start[k] / f.start[0] : values[p];
      set_plant_value(v, f.keys[k], value);
    }
  }
  check_plant_values(v);
  return v;
}

void Evaluator::run_experiments(const std::vector<double>& values,
                                std::vector<experiment::CycleRecord>& per_target) const {
  const auto& xs = spec_->experiments;
  std::vector<std::string> learned(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!needed_[i]) continue;
    const Experiment& x = xs[i];
    PlantValues pv = plant_values(values, i);
    pv.options.noise_seed = x.config.seed;
    plant::RobotPlant plant(x.robot, pv.actuators, pv.options);
    std::unique_ptr<control::Controller> controller = control::make_controller(x.run.config);
    const std::string& state = x.chain_from >= 0 ? learned[static_cast<std::size_t>(x.chain_from)] : initial_state_[i];
    if (!state.empty()) {
      std::istringstream in(state);
      controller->load_learned_state(in);
    }
    for (int c = 1; c <= x.run.cycles; ++c) {
      experiment::CycleRecord rec = experiment::run_cycle(plant, *controller, x.reference, x.run.name, c);
      if (!finite_record(rec))
        throw std::runtime_error(x.name + " cycle " + std::to_string(c) + ": non-finite samples");
      for (std::size_t t = 0; t < spec_->targets.size(); ++t)
        if (spec_->targets[t].experiment == i && spec_->targets[t].cycle == c) per_target[t] = rec;
    }
    std::ostringstream out;
    controller->save_learned_state(out);
    learned[i] = out.str();
  }
}

void Evaluator::residuals_of(std::size_t t, const experiment::CycleRecord& rec, Evaluation& e) const {
  const Target& target = spec_->targets[t];
  TargetFit& fit = e.targets[t];
  if (target.kind == TargetKind::Metric) {
    const auto rows = experiment::compute_metrics(spec_->experiments[target.experiment].config.name, rec);
    for (const auto& row : rows)
      if (row.channel == target.metric_channel.name) fit.ours = target.rms ? row.rms_error : row.max_abs_error;
    e.residuals.push_back(std::sqrt(target.weight) * std::log(std::max(fit.ours, 1e-300) / target.value));
    return;
  }
  const double rate = spec_->experiments[target.experiment].config.control_rate_hz;
  const std::vector<double>& ts = target.recorded.t;
  const double n = static_cast<double>(ts.size());
  for (const auto& [channel, weight] : target.channels) {
    const std::vector<double>& recorded = target.recorded.columns.at(channel.name);
    double sum = 0.0;
    for (std::size_t k = 0; k < ts.size(); ++k) {
      const auto index = static_cast<std::size_t>(std::llround(ts[k] * rate));
      const double d = channel_value(rec, channel, index) - recorded[k];
      sum += d * d;
      e.residuals.push_back(std::sqrt(weight / n) * d);
    }
    fit.channel_rms.push_back(std::sqrt(sum / n));
  }
}

Evaluation Evaluator::evaluate(const std::vector<double>& values, bool keep_records) const {
  Evaluation e;
  std::vector<experiment::CycleRecord> per_target(spec_->targets.size());
  try {
    run_experiments(values, per_target);
  } catch (const std::exception& ex) {
    e.failure = ex.what();
    return e;
  }
  e.targets.resize(spec_->targets.size());
  for (std::size_t t = 0; t < spec_->targets.size(); ++t) residuals_of(t, per_target[t], e);
  double sum = 0.0;
  for (double r : e.residuals) sum += r * r;
  if (!std::isfinite(sum)) {
    e.failure = "non-finite objective";
    e.residuals.clear();
    return e;
  }
  e.valid = true;
  e.objective = std::min(sum, kPenalty);
  if (keep_records) e.records = std::move(per_target);
  return e;
}

}  // namespace armbench::identify
