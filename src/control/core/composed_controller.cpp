#include "control/core/composed_controller.hpp"

#include <algorithm>
#include <cmath>

#include "control/compensators/coupling_compensator.hpp"
#include "control/compensators/pid_compensator.hpp"
#include "control/compensators/rbfn_compensator.hpp"
#include "control/core/learned_state_file.hpp"
#include "control/per_joint.hpp"

namespace armbench::control {
namespace {

/// The factor from the per-sample ec of eq. 15 to the ec the controller reads: 1, or 1 / T.
double ec_factor(const ControllerConfig& cfg) {
  return cfg.flc.error_change_per_second ? 1.0 / cfg.sample_period : 1.0;
}

std::vector<FuzzyLaw> make_fuzzy_laws(const ControllerConfig& cfg, std::size_t p) {
  const auto be = per_joint(cfg.flc.beta_error, p), bec = per_joint(cfg.flc.beta_error_change, p),
             bu = per_joint(cfg.flc.beta_output, p);
  std::vector<FuzzyLaw> laws;
  for (std::size_t i = 0; i < p; ++i)
    laws.emplace_back(FuzzyGains{be[i], bec[i], bu[i]}, cfg.flc.universe_limit, ec_factor(cfg), cfg.safety.voltage_min,
                      cfg.safety.voltage_max);
  return laws;
}

std::optional<SofcLearning> make_sofc(const Preset& preset, const ControllerConfig& cfg, std::size_t p) {
  if (!preset.learns_rule_tables()) return std::nullopt;
  const auto gamma = per_joint(cfg.sofc.gamma, p), varsigma = per_joint(cfg.sofc.varsigma, p);
  std::vector<SofcGains> gains;
  for (std::size_t i = 0; i < p; ++i) gains.push_back({gamma[i], varsigma[i]});
  // consequent_limit 0 means: the output universe's half width L.
  const double limit = cfg.sofc.consequent_limit > 0.0 ? cfg.sofc.consequent_limit : cfg.flc.universe_limit;
  return SofcLearning(std::move(gains), cfg.sofc.forward_gain, limit, cfg.sofc.reward_delay, cfg.sofc.learning_signal);
}

std::vector<PidLaw> make_pid_laws(const ControllerConfig& cfg) {
  const std::size_t n = cfg.num_joints;
  const auto kp = per_joint(cfg.pid.kp, n), ki = per_joint(cfg.pid.ki, n), kd = per_joint(cfg.pid.kd, n);
  std::vector<PidLaw> laws;
  for (std::size_t i = 0; i < n; ++i)
    laws.emplace_back(PidGains{kp[i], ki[i], kd[i], cfg.pid.derivative_filter_tau, cfg.pid.integral_limit},
                      cfg.sample_period);
  return laws;
}

std::unique_ptr<Compensator> make_compensator(const Preset& preset, const ControllerConfig& cfg, std::size_t p,
                                              NetworkState& learned) {
  switch (preset.compensator) {
    case CompensatorKind::None:
      return nullptr;
    case CompensatorKind::Rbfn:
      return std::make_unique<RbfnCompensator>(p, cfg.rbfn, per_joint(cfg.rbfn.input_scale, 2 * p),
                                               per_joint(cfg.rbfn.input_offset, 2 * p),
                                               per_joint(cfg.flc.beta_error, p), cfg.flc.universe_limit, learned);
    case CompensatorKind::Coupling:
      return std::make_unique<CouplingCompensator>(p, cfg.hfnc, ec_factor(cfg), learned);
    case CompensatorKind::Pid: {
      std::vector<PidLaw> laws = make_pid_laws(cfg);
      laws.resize(p);  // the PID term of the fuzzy joints, gains of the same index
      return std::make_unique<PidCompensator>(std::move(laws), cfg.safety.voltage_min, cfg.safety.voltage_max);
    }
  }
  return nullptr;
}

LearnedState initial_learned_state(const Preset& preset, const ControllerConfig& cfg, std::size_t p) {
  // FLC: the fixed state-evaluation table; SOFC: learns from an all-zero table.
  LearnedState s;
  s.rule_tables.assign(p, preset.learns_rule_tables() ? zero_table() : state_evaluation_table(cfg.flc.universe_limit));
  return s;  // the network state is sized and initialised by the compensator's network
}

}  // namespace

ComposedController::ComposedController(const ControllerConfig& cfg)
    : preset_(preset_of(cfg.kind)),
      n_(cfg.num_joints),
      p_(preset_.has_fuzzy_joints() ? cfg.paper_joints : 0),
      safety_(cfg.safety, n_),
      fuzzy_(make_fuzzy_laws(cfg, p_)),
      sofc_(make_sofc(preset_, cfg, p_)),
      pid_(make_pid_laws(cfg)),
      learned_(initial_learned_state(preset_, cfg, p_)),
      compensator_(make_compensator(preset_, cfg, p_, learned_.network)) {
  cycle_.e_prev.assign(n_, 0.0);
  cycle_.u_prev.assign(p_, 0.0);
  cycle_.pid.assign(n_, PidState{});
  cycle_.firings.assign(sofc_ ? sofc_->history_size() : 0, RuleFiring{});
  cycle_.law_part.assign(n_, 0.0);
  cycle_.compensator_part.assign(n_, 0.0);
  cycle_.safety = safety_.make_state();
  scratch_.e.assign(n_, 0.0);
  scratch_.ec.assign(n_, 0.0);
  reset();
}

ComposedController::~ComposedController() = default;

void ComposedController::reset() noexcept {
  for (PidState& s : cycle_.pid) s.reset();
  std::fill(cycle_.e_prev.begin(), cycle_.e_prev.end(), 0.0);
  std::fill(cycle_.u_prev.begin(), cycle_.u_prev.end(), 0.0);
  std::fill(cycle_.firings.begin(), cycle_.firings.end(), RuleFiring{});
  std::fill(cycle_.law_part.begin(), cycle_.law_part.end(), 0.0);
  std::fill(cycle_.compensator_part.begin(), cycle_.compensator_part.end(), 0.0);
  safety_.reset(cycle_.safety);
  cycle_.samples = 0;
  if (compensator_) compensator_->reset_cycle();
}

void ComposedController::update(std::int64_t k, std::span<const double> reference, std::span<const double> measured,
                                std::span<double> command) noexcept {
  if (reference.size() < n_ || measured.size() < n_ || command.size() < n_) {
    std::fill(command.begin(), command.end(), 0.0);
    SafetyLayer::raise(cycle_.safety, FaultCode::NonFiniteInternal, k, -1);
    return;
  }
  const auto ref = reference.first(n_);
  const auto meas = measured.first(n_);
  if (!safety_.admit(cycle_.safety, k, ref, meas, cycle_.has_previous(), command)) {
    if (safety_.zeroes_on_fault()) {
      std::fill(cycle_.law_part.begin(), cycle_.law_part.end(), 0.0);
      std::fill(cycle_.compensator_part.begin(), cycle_.compensator_part.end(), 0.0);
    }
    return;
  }
  compute_errors(ref, meas);
  run_fuzzy_joints();
  run_compensator(k, ref);
  run_pid_joints();
  commit(k, ref, command);
}

void ComposedController::compute_errors(std::span<const double> ref, std::span<const double> meas) noexcept {
  const bool has_prev = cycle_.has_previous();
  for (std::size_t i = 0; i < n_; ++i) {
    scratch_.e[i] = ref[i] - meas[i];                                    // eq. 14
    scratch_.ec[i] = has_prev ? scratch_.e[i] - cycle_.e_prev[i] : 0.0;  // eq. 15
  }
}

void ComposedController::run_fuzzy_joints() noexcept {
  for (std::size_t i = 0; i < p_; ++i) {
    const FuzzyStep s = fuzzy_[i].step(learned_.rule_tables[i], scratch_.e[i], scratch_.ec[i], cycle_.u_prev[i]);
    cycle_.law_part[i] = s.u;                                                                // eqs. 14-16
    if (sofc_) sofc_->learn(i, s, cycle_.samples, cycle_.firings, learned_.rule_tables[i]);  // eq. 2
  }
}

void ComposedController::run_compensator(std::int64_t k, std::span<const double> ref) noexcept {
  std::fill(cycle_.compensator_part.begin(), cycle_.compensator_part.end(), 0.0);
  if (!compensator_) return;
  const CompensatorSample sample{ref.first(p_), std::span<const double>(scratch_.e).first(p_),
                                 std::span<const double>(scratch_.ec).first(p_)};
  compensator_->evaluate(sample, std::span<double>(cycle_.compensator_part).first(p_));  // u_R(k) at theta(k)
  if (!compensator_->learn(sample)) SafetyLayer::raise(cycle_.safety, FaultCode::NonFiniteInternal, k, -1);
}

void ComposedController::run_pid_joints() noexcept {
  for (std::size_t i = p_; i < n_; ++i)
    cycle_.law_part[i] = pid_[i].update(cycle_.pid[i], scratch_.e[i], safety_.voltage_min(), safety_.voltage_max());
}

void ComposedController::commit(std::int64_t k, std::span<const double> ref, std::span<double> command) noexcept {
  bool finite = true;
  for (std::size_t i = 0; i < n_; ++i)
    finite = finite && std::isfinite(cycle_.law_part[i] + cycle_.compensator_part[i]);
  if (!finite) {
    SafetyLayer::raise(cycle_.safety, FaultCode::NonFiniteInternal, k, -1);
    safety_.hold(cycle_.safety, command);
    return;
  }
  for (std::size_t i = 0; i < n_; ++i) {
    command[i] = safety_.clamp(cycle_.law_part[i] + cycle_.compensator_part[i]);  // eq. 17, clamped
    safety_.accept(cycle_.safety, i, ref[i], command[i]);
    cycle_.e_prev[i] = scratch_.e[i];
  }
  for (std::size_t i = 0; i < p_; ++i) cycle_.u_prev[i] = cycle_.law_part[i];
  ++cycle_.samples;
}

void ComposedController::last_command_parts(std::span<double> law, std::span<double> compensator) const noexcept {
  for (std::size_t i = 0; i < n_ && i < law.size(); ++i) law[i] = cycle_.law_part[i];
  for (std::size_t i = 0; i < n_ && i < compensator.size(); ++i) compensator[i] = cycle_.compensator_part[i];
}

namespace {
LearnedFileLayout file_layout(const Preset& preset, std::size_t n, std::size_t p,
                              const std::optional<SofcLearning>& sofc, const Compensator* c) {
  LearnedFileLayout l;
  l.controller = preset.name;
  l.joints = n;
  l.fuzzy_joints = p;
  l.rule_tables = preset.learns_rule_tables();
  if (sofc) l.rule_limit = sofc->consequent_limit();
  if (c) l.network = c->network_layout();
  return l;
}
}  // namespace

void ComposedController::save_learned_state(std::ostream& out) const {
  write_learned_state(out, file_layout(preset_, n_, p_, sofc_, compensator_.get()), learned_);
}

void ComposedController::load_learned_state(std::istream& in) {
  LearnedState loaded = read_learned_state(in, file_layout(preset_, n_, p_, sofc_, compensator_.get()), learned_);
  learned_.rule_tables = std::move(loaded.rule_tables);
  if (compensator_) compensator_->restore(loaded.network);
}

}  // namespace armbench::control
