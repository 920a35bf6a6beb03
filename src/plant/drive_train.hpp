#pragma once
// One joint's drive train, integrated by the plant every physics step (no Bullet in here).
//
// Inputs (per step): command voltage (V), link position q and velocity qd at the joint (SI), dt.
// Output           : the transmission force/torque on the link (N or N m, SI), whose reaction
//                    (divided by the ratio) loads the motor.
// Chain: u -> clamp(+-command_limit) -> amplifier (voltage, current or velocity mode, optional IR
//        compensation; models/README.md "Amplifier modes") -> clamp(+-supply) -> armature
//        L di/dt = V - R i - Kb w (exact exponential over dt for frozen w; |i| <= current_limit)
//        -> rotor J_m dw/dt = Kt i - tau_t / r - friction_m(w)   (semi-implicit; stick-slip)
//        -> transmission tau_t = dz(theta_m / r - q) k + c (w / r - qd) in contact, 0 inside the
//           backlash gap (dead band of total width `backlash`), never pulling.
// The rotor inertia is integrated on the motor side, so its reflected inertia J_m r^2 acts on the
// link through the stiff transmission rather than being added as an armature term.
#include "model/actuator_model.hpp"

namespace armbench::plant {

struct MotorState {
  double angle = 0.0;                ///< motor shaft angle, rad (0 at joint position 0)
  double speed = 0.0;                ///< rad/s
  double current = 0.0;              ///< A
  double voltage = 0.0;              ///< amplifier output (terminal) voltage, V
  double tach_speed = 0.0;           ///< filtered tachometer reading of the motor speed, rad/s (velocity mode)
  double command = 0.0;              ///< command after the +-command_limit clamp, V
  double transmission_torque = 0.0;  ///< on the link, N or N m
  double deflection = 0.0;           ///< theta_m / r - q at the joint, m or rad (inside +-backlash/2: no contact)
  bool command_saturated = false;    ///< the command exceeded +-command_limit
  bool voltage_saturated = false;    ///< the amplifier hit its supply rail
  bool current_limited = false;      ///< the current limit was active
  bool stuck = true;                 ///< motor held by static friction
};

/// Coulomb + Stribeck magnitude at speed v (>= 0 result): Fc + (Fs - Fc) exp(-(v/vs)^2).
double friction_magnitude(const model::FrictionSpec& f, double v);

class DriveTrain {
 public:
  DriveTrain() = default;
  DriveTrain(const model::ActuatorSpec& spec, bool friction) : spec_(spec), friction_(friction), ratio_(spec.ratio()) {}

  /// Motor aligned with the link at q (backlash centred), at rest, no current.
  void reset(double q);
  /// Advances the drive by dt; returns the transmission force/torque on the link for this step.
  double step(double command_volts, double q, double qd, double dt);

  const MotorState& state() const { return state_; }
  const model::ActuatorSpec& spec() const { return spec_; }
  double ratio() const { return ratio_; }

 private:
  double transmission(double q, double qd) const;
  double amplifier(double command_volts, double dt);
  double current_loop_voltage() const;
  double velocity_loop_voltage();
  void update_decays(double dt);
  void armature(double v, double dt);
  void rotor(double tau_link, double dt);
  model::ActuatorSpec spec_;
  bool friction_ = true;
  double ratio_ = 1.0;
  double decay_dt_ = 0.0;       ///< the dt decay_ was computed for (0: none yet)
  double decay_ = 0.0;          ///< exp(-R dt / L)
  double current_decay_ = 0.0;  ///< exp(-2 pi current_bandwidth dt)
  double tach_decay_ = 0.0;     ///< exp(-2 pi tach_bandwidth dt)
  MotorState state_;
};

}  // namespace armbench::plant
