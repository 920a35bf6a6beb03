#pragma once
// The drive train of each joint, read from models/rvm1_slide.actuators.yaml (SI units throughout).
//
// Inputs : the actuator YAML (one entry per joint J1..J6, unknown keys rejected; every key required
//          but the amplifier mode keys, whose defaults are the voltage-mode amplifier).
// Outputs: ActuatorSet, one immutable ActuatorSpec per joint, consumed by the plant's drive model:
//          command voltage -> saturation (+-command_limit) -> amplifier (mode: voltage, current or
//          velocity; supply rail; optional IR compensation)
//          -> DC motor (L di/dt = V - R i - Kb w, |i| <= current_limit; J_m dw/dt = Kt i - ...)
//          -> gearbox / ball screw (ratio) with a backlash dead band and a stiff damped transmission
//          -> link force/torque. Friction on the motor side and on the joint side. Motor-shaft encoder.
// Errors : ConfigError naming the file, line, field (e.g. "actuators.J3.transmission.gear_ratio") and
//          the value: missing/unknown keys, NaN/inf, non-positive ratios, constants or counts.
#include <array>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>

#include "common/robot_layout.hpp"

namespace armbench {
class YamlNode;
}

namespace armbench::model {

/// Coulomb + Stribeck + viscous friction: F(v) = sign(v) (Fc + (Fs - Fc) exp(-(v/vs)^2)) + b v.
/// `breakaway` (Fs) is the static friction a force must exceed to start motion (>= coulomb).
/// Motor side: exact stick-slip (sign() with sticking). Joint side: sign(v) is smoothed to
/// tanh(v / smoothing_velocity), a scale chosen per joint so the explicit law is stable at the
/// physics step (models/README.md), unless PlantOptions::exact_joint_stiction.
struct FrictionSpec {
  double coulomb = 0.0;             ///< N m (motor side, revolute joints) or N (slide joint side)
  double breakaway = 0.0;           ///< static friction, >= coulomb
  double stribeck_velocity = 1.0;   ///< rad/s or m/s, > 0
  double viscous = 0.0;             ///< N m s/rad or N s/m
  double smoothing_velocity = 0.0;  ///< joint side only: tanh scale, rad/s or m/s (> 0)
};

/// What the servo amplifier regulates (models/README.md "Amplifier modes" has the equations):
///  Voltage : V = gain u (a PWM amplifier without inner loops; the committed model),
///  Current : i_ref = (u / command_limit) current_limit through a first-order current loop
///            (a torque-mode amplifier),
///  Velocity: w_ref = (u / command_limit) supply / kb, V = G (w_ref - w_tach) + kb w_ref with a
///            first-order tachometer filter (a velocity-mode amplifier with tachometer feedback).
enum class AmplifierMode : std::uint8_t { Voltage, Current, Velocity };
inline constexpr std::string_view kAmplifierModeNames[] = {"voltage", "current", "velocity"};

struct ActuatorSpec {
  JointKind kind = JointKind::Revolute;
  // Amplifier (current limited).
  AmplifierMode amplifier_mode = AmplifierMode::Voltage;
  double command_limit = 10.0;        ///< V, the PCI-8136 D/A range: commands are clamped to +-this
  double amplifier_gain = 2.4;        ///< motor volts per command volt
  double supply_voltage = 24.0;       ///< V, the amplifier's output rail
  double current_limit = 4.0;         ///< A, amplifier current limit
  double current_bandwidth = 1000.0;  ///< Hz, current loop (current mode)
  double velocity_gain = 50.0;        ///< velocity loop gain G / kb, V/(rad/s) per V s/rad (velocity mode)
  double tach_bandwidth = 500.0;      ///< Hz, tachometer filter (velocity mode)
  double ir_compensation = 0.0;       ///< V += ir_compensation R i (voltage and velocity modes; 0: off)
  // Brushed DC motor.
  double kt = 0.05;             ///< N m / A
  double kb = 0.05;             ///< V s / rad
  double resistance = 3.0;      ///< ohm
  double inductance = 2e-3;     ///< H
  double rotor_inertia = 2e-5;  ///< kg m^2 (rotor + encoder disc + first gear stage)
  // Transmission.
  double gear_ratio = 100.0;    ///< motor revolutions per joint revolution (J1: per screw revolution)
  double screw_lead = 0.0;      ///< m per screw revolution (prismatic J1 only, 0 for revolute joints)
  double backlash = 0.0;        ///< total dead band at the joint, m or rad
  double stiffness = 1e4;       ///< transmission stiffness at the joint, N/m or N m/rad
  double damping = 10.0;        ///< transmission damping at the joint, N s/m or N m s/rad
  FrictionSpec motor_friction;  ///< on the motor shaft (N m, rad/s)
  FrictionSpec joint_friction;  ///< at the joint output (N or N m; m/s or rad/s)
  // Motor-shaft incremental encoder.
  int encoder_ppr = 200;  ///< pulses (lines) per motor revolution
  int quadrature = 4;     ///< edges counted per pulse (x1, x2 or x4)

  /// Motor radians per joint unit (rad for revolute, m for the slide): N, or N 2 pi / lead.
  double ratio() const {
    return kind == JointKind::Prismatic ? gear_ratio * 2.0 * std::numbers::pi / screw_lead : gear_ratio;
  }
  /// Encoder counts per motor radian.
  double counts_per_motor_rad() const { return encoder_ppr * quadrature / (2.0 * std::numbers::pi); }
};

using ActuatorSet = std::array<ActuatorSpec, kNumJoints>;

/// Reads and validates the actuator YAML (see models/rvm1_slide.actuators.yaml for the layout).
ActuatorSet load_actuators(const std::string& path);
/// Same, from text; `name` stands in for the file name in errors (tests).
ActuatorSet parse_actuators(const std::string& text, const std::string& name);
/// Same, from a parsed document (one edited by --set overrides: experiment/overrides.hpp).
ActuatorSet read_actuators(const YamlNode& root);

}  // namespace armbench::model
