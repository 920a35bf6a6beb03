#pragma once
// The one implementation of the Controller interface: a composition of parts chosen by a preset
// (controller_kinds.hpp), wrapped in the safety layer.
//
// Inputs  (update): k, theta_r(k) and theta_y(k) of the N controlled joints (mm / deg).
// Outputs (update): u*(k) in volts, clamped to [voltage_min, voltage_max];
//   last_command_parts(): the law part u_i(k) (fuzzy law, or PID) and the compensator part u_R,i(k).
// Per sample, in this order:
//   1. safety: a non-finite input or a reference jump => nothing is learned, no state advances,
//      the output is the last safe command (or zero), the first fault is latched;
//   2. e_i = theta_r - theta_y (eq. 14), ec_i = e_i - e_i(k-1) (eq. 15; 0 on a cycle's first sample);
//   3. fuzzy joints i < P: u_i from the fuzzy law (eqs. 14-16); a learning preset then modifies
//      the rules that fired at k-d (eq. 2), so the new table applies from k+1;
//   4. the compensator, if any: u_R(k) evaluated at theta(k), then trained on e(k);
//   5. joints i >= P: the PID law;
//   6. u*_i = clamp(u_i + u_R,i) (eq. 17). A non-finite u* latches NonFiniteInternal and holds the
//      last safe command; a rejected non-finite network candidate latches it too, while the
//      sample's command (from valid parameters) is still output.
// State: LearnedState (kept across cycles, the learned-state file), CycleState (cleared by reset()),
//   Scratch (per sample); see controller_state.hpp. All memory is allocated in the constructor.
#include <memory>
#include <optional>
#include <vector>

#include "control/compensators/compensator.hpp"
#include "control/controller.hpp"
#include "control/controller_kinds.hpp"
#include "control/controller_params.hpp"
#include "control/core/controller_state.hpp"
#include "control/fuzzy/fuzzy_law.hpp"
#include "control/fuzzy/sofc_learning.hpp"
#include "control/pid/pid_law.hpp"
#include "control/safety/safety_layer.hpp"

namespace armbench::control {

class ComposedController final : public Controller {
 public:
  /// cfg must have passed validate() (controller_factory.hpp); make_controller() ensures it.
  explicit ComposedController(const ControllerConfig& cfg);
  ComposedController(const ComposedController&) = delete;  // the compensator is bound to learned_
  ComposedController& operator=(const ComposedController&) = delete;
  ~ComposedController() override;

  std::string_view name() const noexcept override { return preset_.name; }
  std::size_t num_joints() const noexcept override { return n_; }
  void reset() noexcept override;
  void update(std::int64_t k, std::span<const double> reference, std::span<const double> measured,
              std::span<double> command) noexcept override;
  void last_command_parts(std::span<double> law, std::span<double> compensator) const noexcept override;
  Fault fault() const noexcept override { return cycle_.safety.fault; }
  void clear_fault() noexcept override { cycle_.safety.fault = Fault{}; }
  void save_learned_state(std::ostream& out) const override;
  void load_learned_state(std::istream& in) override;

  // Introspection for tests and tools.
  const Preset& preset() const noexcept { return preset_; }
  std::size_t num_fuzzy_joints() const noexcept { return p_; }
  const RuleTable& rule_table(std::size_t joint) const { return learned_.rule_tables.at(joint); }
  const LearnedState& learned_state() const noexcept { return learned_; }
  /// The compensator's largest hidden activation at the last sample (Compensator::activity), 0 without one.
  double compensator_activity() const noexcept { return compensator_ ? compensator_->activity() : 0.0; }

 private:
  void compute_errors(std::span<const double> ref, std::span<const double> meas) noexcept;
  void run_fuzzy_joints() noexcept;
  void run_compensator(std::int64_t k, std::span<const double> ref) noexcept;
  void run_pid_joints() noexcept;
  void commit(std::int64_t k, std::span<const double> ref, std::span<double> command) noexcept;

  const Preset& preset_;
  std::size_t n_;  // all controlled joints
  std::size_t p_;  // fuzzy joints (0 for a PID-only preset)

  // The parts (immutable after construction).
  SafetyLayer safety_;
  std::vector<FuzzyLaw> fuzzy_;       // one per fuzzy joint
  std::optional<SofcLearning> sofc_;  // when the preset learns its rule tables
  std::vector<PidLaw> pid_;           // one per joint (used on joints P..N-1)

  LearnedState learned_;
  std::unique_ptr<Compensator> compensator_;  // trains learned_.network; declared after it
  CycleState cycle_;
  Scratch scratch_;
};

}  // namespace armbench::control
