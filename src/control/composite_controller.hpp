#pragma once
// The one implementation of every controller kind behind the Controller interface: per-joint
// laws on the first paper_joints joints (fixed FLC, SOFC), an optional network compensator
// across them (RBFN for the SFRBFNC, coupling network for the HFNC), PID on the remaining
// joints (on all joints for kind `pid`), and the safety layer around all of it.
//
// Inputs  (update): k, theta_r(k) and theta_y(k) of num_joints joints (mm / deg).
// Outputs (update): u*(k) in volts, clamped to [voltage_min, voltage_max].
//   fuzzy part: u_i(k) of eq. (16) (FLC/SOFC) or the PID output; network part: u_R,i(k).
// Per sample, for paper joint i (section 3.3):
//   e_i = theta_r - theta_y (14), ec_i = e_i - e_i(k-1) (15; 0 on the first sample after reset),
//   du_i = beta^3 * defuzzify(table_i, fire(beta^1 e_i, beta^2 ec_i)), u_i = u_i(k-1) + du_i (16),
//   SOFC: the rules that fired at k-d are modified by eq. (2) after du_i is computed, so the
//   modified table applies from k+1; SFRBFNC: u*_i = u_i + u_R,i (17), the RBFN evaluated at
//   X(k) with theta(k) and then trained on e(k) (11-13).
// Safety: any non-finite input or a reference jump beyond the bound => nothing is learned, no
//   dynamic state advances, the output is the last safe command (or zero) and fault() latches
//   the first such sample until clear_fault() or reset(). A rejected non-finite network
//   candidate latches NonFiniteInternal and the command is still the valid one.
#include <memory>
#include <vector>

#include "control/controller.hpp"
#include "control/controller_params.hpp"
#include "control/coupling_network.hpp"
#include "control/fuzzy_rule_table.hpp"
#include "control/pid_joint.hpp"
#include "control/rbf_network.hpp"

namespace armbench::control {

class CompositeController final : public Controller {
 public:
  /// cfg must have passed validate() (controller_factory.hpp); make_controller() ensures it.
  explicit CompositeController(const ControllerConfig& cfg);

  std::string_view name() const noexcept override { return to_string(kind_); }
  std::size_t num_joints() const noexcept override { return n_; }
  void reset() noexcept override;
  void update(std::int64_t k, std::span<const double> reference, std::span<const double> measured,
              std::span<double> command) noexcept override;
  void last_command_parts(std::span<double> fuzzy, std::span<double> network) const noexcept override;
  Fault fault() const noexcept override { return fault_; }
  void clear_fault() noexcept override { fault_ = Fault{}; }
  void save_learned_state(std::ostream& out) const override;
  void load_learned_state(std::istream& in) override;

  // Introspection for tests and tools.
  std::size_t num_fuzzy_joints() const noexcept { return p_; }
  const RuleTable& rule_table(std::size_t joint) const { return tables_.at(joint); }
  const RbfNetwork* rbfn() const noexcept { return rbfn_.get(); }
  const CouplingNetwork* coupling() const noexcept { return coupling_.get(); }

 private:
  bool learns_table() const noexcept { return kind_ == ControllerKind::Sofc || kind_ == ControllerKind::Sfrbfnc; }
  void raise(FaultCode code, std::int64_t k, int joint) noexcept;
  void modify_rules(std::size_t joint, const RuleFiring& firing, double scaled_e, double scaled_ec) noexcept;

  ControllerKind kind_;
  std::size_t n_;  // all controlled joints
  std::size_t p_;  // joints under the fuzzy law (0 for kind pid)
  double universe_;
  double ec_factor_;  // 1, or 1 / sample_period when ec is read per second
  std::vector<double> beta_e_, beta_ec_, beta_u_, gamma_, varsigma_;
  double forward_gain_, consequent_limit_;
  std::size_t delay_;
  std::vector<double> input_scale_, input_offset_;
  double hfnc_input_scale_;
  double vmin_, vmax_;
  std::vector<double> max_jump_;
  FaultAction fault_action_;

  // Learned state
  std::vector<RuleTable> tables_;
  std::unique_ptr<RbfNetwork> rbfn_;
  std::unique_ptr<CouplingNetwork> coupling_;

  // Dynamic state (cleared by reset)
  std::vector<PidJoint> pid_;
  std::vector<double> e_prev_, u_prev_, ref_prev_, last_safe_, fuzzy_part_, network_part_;
  std::vector<RuleFiring> firing_history_;  // ring of (delay_+1) x p_ firings (reward delay d)
  std::size_t samples_seen_ = 0;
  bool has_prev_ = false;
  Fault fault_;

  // Scratch
  std::vector<double> e_, x_, scaled_e_, scaled_ec_;
};

}  // namespace armbench::control
