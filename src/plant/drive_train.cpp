// DC servo drive train (see drive_train.hpp).
#include "plant/drive_train.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace armbench::plant {

double friction_magnitude(const model::FrictionSpec& f, double v) {
  const double x = v / f.stribeck_velocity;
  return f.coulomb + (f.breakaway - f.coulomb) * std::exp(-x * x);
}

void DriveTrain::reset(double q) {
  state_ = MotorState{};
  state_.angle = q * ratio_;
  state_.stuck = true;
}

double DriveTrain::transmission(double q, double qd) const {
  const double delta = state_.angle / ratio_ - q;
  const double half_gap = 0.5 * spec_.backlash;
  double engaged;
  if (delta > half_gap)
    engaged = delta - half_gap;
  else if (delta < -half_gap)
    engaged = delta + half_gap;
  else
    return 0.0;  // inside the dead band: no contact
  const double tau = spec_.stiffness * engaged + spec_.damping * (state_.speed / ratio_ - qd);
  // Gear flanks push, they never pull: the damping term may not reverse the contact force.
  return engaged > 0.0 ? std::max(tau, 0.0) : std::min(tau, 0.0);
}

void DriveTrain::update_decays(double dt) {
  if (dt == decay_dt_) return;  // the decays over dt, computed once per step size
  decay_ = std::exp(-spec_.resistance * dt / spec_.inductance);
  current_decay_ = std::exp(-2.0 * std::numbers::pi * spec_.current_bandwidth * dt);
  tach_decay_ = std::exp(-2.0 * std::numbers::pi * spec_.tach_bandwidth * dt);
  decay_dt_ = dt;
}

// Current (torque) mode: i_ref = (u / command_limit) i_max, first-order loop
// i(t + dt) = i_ref + (i - i_ref) exp(-2 pi f_c dt); the amplifier outputs the voltage that makes
// the armature (exact over dt, see armature()) reach that current, within its rail.
double DriveTrain::current_loop_voltage() const {
  const MotorState& s = state_;
  const double i_ref = s.command / spec_.command_limit * spec_.current_limit;
  const double i_next = i_ref + (s.current - i_ref) * current_decay_;
  const double i_inf = (i_next - s.current * decay_) / (1.0 - decay_);
  return spec_.resistance * i_inf + spec_.kb * s.speed;
}

// Velocity mode with tachometer feedback: w_ref = (u / command_limit) supply / kb (full command =
// no-load speed at the rail), tachometer w_t low-pass filtered at f_t,
// V = G (w_ref - w_t) + kb w_ref with G = velocity_gain kb.
double DriveTrain::velocity_loop_voltage() {
  MotorState& s = state_;
  s.tach_speed = s.speed + (s.tach_speed - s.speed) * tach_decay_;
  const double w_ref = s.command / spec_.command_limit * spec_.supply_voltage / spec_.kb;
  return spec_.velocity_gain * spec_.kb * (w_ref - s.tach_speed) + spec_.kb * w_ref;
}

// Card output clamp and amplifier: the command after the clamp and the terminal voltage.
double DriveTrain::amplifier(double command_volts, double dt) {
  MotorState& s = state_;
  const double u = std::isfinite(command_volts) ? command_volts : 0.0;
  s.command = std::clamp(u, -spec_.command_limit, spec_.command_limit);
  s.command_saturated = std::abs(u) > spec_.command_limit;
  update_decays(dt);
  double v_amp = 0.0;
  switch (spec_.amplifier_mode) {
    case model::AmplifierMode::Voltage:
      v_amp = spec_.amplifier_gain * s.command;
      break;
    case model::AmplifierMode::Current:
      v_amp = current_loop_voltage();
      break;
    case model::AmplifierMode::Velocity:
      v_amp = velocity_loop_voltage();
      break;
  }
  // IR compensation: the resistive drop of the last current added (a current loop needs none).
  if (spec_.ir_compensation > 0.0 && spec_.amplifier_mode != model::AmplifierMode::Current)
    v_amp += spec_.ir_compensation * spec_.resistance * s.current;
  s.voltage_saturated = std::abs(v_amp) > spec_.supply_voltage;
  return std::clamp(v_amp, -spec_.supply_voltage, spec_.supply_voltage);
}

// Armature: exact solution of L di/dt = v - R i - Kb w over dt with w frozen (stable for any dt).
void DriveTrain::armature(double v, double dt) {
  MotorState& s = state_;
  const double i_inf = (v - spec_.kb * s.speed) / spec_.resistance;
  update_decays(dt);
  double i = i_inf + (s.current - i_inf) * decay_;
  s.current_limited = std::abs(i) > spec_.current_limit;
  if (s.current_limited) {
    // The amplifier's current loop lowers its output to hold the limit: V = R i + Kb w.
    i = std::clamp(i, -spec_.current_limit, spec_.current_limit);
    v = std::clamp(spec_.resistance * i + spec_.kb * s.speed, -spec_.supply_voltage, spec_.supply_voltage);
  }
  s.current = i;
  s.voltage = v;
}

// Rotor: J_m dw/dt = Kt i - tau_link / r - b w - Coulomb/Stribeck (viscous implicit), stick-slip.
void DriveTrain::rotor(double tau_link, double dt) {
  MotorState& s = state_;
  const double J = spec_.rotor_inertia;
  const double drive = spec_.kt * s.current - tau_link / ratio_;
  const auto& f = spec_.motor_friction;
  const double b = friction_ ? f.viscous : 0.0;
  double w = s.speed;
  if (!friction_) {
    w = (J * w + dt * drive) / (J + b * dt);
    s.stuck = false;
  } else if (s.stuck || w == 0.0) {
    // Sticking: static friction holds the rotor until the drive exceeds break-away.
    if (std::abs(drive) <= f.breakaway) {
      w = 0.0;
      s.stuck = true;
    } else {
      w = dt * (drive - std::copysign(f.breakaway, drive)) / (J + b * dt);
      s.stuck = false;
    }
  } else {
    const double fr = std::copysign(friction_magnitude(f, w), w);
    const double w_new = (J * w + dt * (drive - fr)) / (J + b * dt);
    if (w_new * w < 0.0) {
      // Friction would reverse the motion within the step: the rotor stops here (stick if the
      // drive is below break-away, otherwise it breaks away the other way next step).
      w = 0.0;
      s.stuck = std::abs(drive) <= f.breakaway;
    } else {
      w = w_new;
    }
  }
  s.speed = w;
  s.angle += w * dt;  // symplectic Euler
}

double DriveTrain::step(double command_volts, double q, double qd, double dt) {
  const double tau_link = transmission(q, qd);
  state_.transmission_torque = tau_link;
  state_.deflection = state_.angle / ratio_ - q;
  armature(amplifier(command_volts, dt), dt);
  rotor(tau_link, dt);
  return tau_link;
}

}  // namespace armbench::plant
