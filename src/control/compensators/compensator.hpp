#pragma once
// The compensator interface: a term added to the joint law's output on the fuzzy joints,
//
//   u*_i(k) = u_i(k) + u_R,i(k)                                                         (eq. 17)
//
// stated once here and applied once in core/composed_controller.cpp (then clamped to the
// voltage range). u_i is the fuzzy law's output (FLC / SOFC); u_R,i is the compensator's.
// Implementations: the SFRBFNC's RBFN trained by LM (rbfn_compensator.hpp), the HFNC's coupling
// network (coupling_compensator.hpp), a PID term (pid_compensator.hpp).
//
// Inputs (one sample k, the P fuzzy joints, controller units mm / deg):
//   reference     theta_r,i(k)
//   error         e_i(k) = theta_r,i(k) - theta_y,i(k)                                  (eq. 14)
//   error_change  ec_i(k) = e_i(k) - e_i(k-1) per sample, 0 on the first sample of a cycle (eq. 15)
// Outputs:
//   evaluate()  u_R,i(k), volts, P values; computed before learn() at the same sample
//   learn()     trains on e(k) at the input of the last evaluate(); false when a non-finite
//               candidate was rejected (the learned state is then unchanged)
// Real-time contract: evaluate/learn/reset_cycle allocate nothing and never throw. A compensator
// with a network trains a NetworkState the caller owns (the controller's LearnedState).
#include <optional>
#include <span>

#include "control/networks/network_state.hpp"

namespace armbench::control {

struct CompensatorSample {
  std::span<const double> reference;
  std::span<const double> error;
  std::span<const double> error_change;
};

class Compensator {
 public:
  virtual ~Compensator() = default;

  /// Clears per-cycle state (a PID term's integrators); learned state is kept.
  virtual void reset_cycle() noexcept {}
  virtual void evaluate(const CompensatorSample& sample, std::span<double> u_R) noexcept = 0;
  virtual bool learn(const CompensatorSample& sample) noexcept = 0;

  /// The structure of the network this compensator trains (the learned-state file's sections),
  /// or nullopt when it learns nothing.
  virtual std::optional<NetworkLayout> network_layout() const noexcept { return std::nullopt; }
  /// The largest hidden-unit activation at the last evaluate() (an RBFN's largest Gaussian, 0 to
  /// 1), for health reports (docs/readings.md); 0 for a compensator without such units.
  virtual double activity() const noexcept { return 0.0; }
  /// Adopts loaded parameters (size-checked by the caller) into the bound NetworkState,
  /// applying the network's own projections (e.g. RBF widths >= min_width).
  virtual void restore(const NetworkState& /*loaded*/) {}
};

}  // namespace armbench::control
