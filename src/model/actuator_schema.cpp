// The declarations of every drive-train parameter (see actuator_schema.hpp), one row each.
#include "model/actuator_schema.hpp"

namespace armbench::model {
namespace {

using params::per_joint_field;
using AS = ActuatorSet;
using A = ActuatorSpec;
using F = FrictionSpec;

constexpr double kQuadratures[] = {1.0, 2.0, 4.0};

bool prismatic(std::size_t joint) { return kJointKinds[joint] == JointKind::Prismatic; }

// The amplifier's mode and its loops: optional keys (the defaults are the voltage-mode amplifier
// every committed result was made with). The paper does not state its amplifiers' mode.
void add_amplifier_mode(params::Schema<AS>& s) {
  s.add(per_joint_field<AS, &A::amplifier_mode>(
      {.key = "amplifier.mode",
       .unit = "",
       .source = "not stated by the paper (+-10 V commands); voltage: the committed model",
       .meaning = "what the amplifier regulates: voltage, current (torque) or velocity (tachometer)",
       .choices = kAmplifierModeNames}));
  s.add(per_joint_field<AS, &A::current_bandwidth>(
      {.key = "amplifier.current_bandwidth",
       .unit = "Hz",
       .physical = params::positive(),
       .source = "estimate: torque-mode servo amplifiers close the current loop at 0.5-2 kHz",
       .meaning = "current-loop bandwidth (current mode)"}));
  s.add(per_joint_field<AS, &A::velocity_gain>({.key = "amplifier.velocity_gain",
                                                .unit = "1",
                                                .physical = params::positive(),
                                                .source = "estimate: G = 50 kb, a stiff tachometer loop",
                                                .meaning = "velocity-loop gain G / kb (velocity mode)"}));
  s.add(per_joint_field<AS, &A::tach_bandwidth>({.key = "amplifier.tach_bandwidth",
                                                 .unit = "Hz",
                                                 .physical = params::positive(),
                                                 .source = "estimate: tachometer ripple filters of a few hundred Hz",
                                                 .meaning = "tachometer filter bandwidth (velocity mode)"}));
  s.add(per_joint_field<AS, &A::ir_compensation>(
      {.key = "amplifier.ir_compensation",
       .unit = "1",
       .physical = params::closed(0.0, 1.0),
       .source = "estimate: off (0); IR compensation adds an estimate of the resistive drop",
       .meaning = "V += ir_compensation R i (voltage and velocity modes)"}));
}

void add_amplifier_and_motor(params::Schema<AS>& s) {
  s.add(per_joint_field<AS, &A::command_limit>({.key = "amplifier.command_limit",
                                                .unit = "V",
                                                .physical = params::positive(),
                                                .source = "the PCI-8136 D/A range: user programs clamp to +-10 V",
                                                .meaning = "commands are clamped to +-this",
                                                .required = true}));
  s.add(
      per_joint_field<AS, &A::amplifier_gain>({.key = "amplifier.gain",
                                               .unit = "V/V",
                                               .physical = params::positive(),
                                               .source = "estimate: maps the full +-10 V command onto the 24 V supply",
                                               .meaning = "motor volts per command volt",
                                               .required = true}));
  s.add(per_joint_field<AS, &A::supply_voltage>({.key = "amplifier.supply_voltage",
                                                 .unit = "V",
                                                 .physical = params::positive(),
                                                 .source = "RV-M1 motors are 24 V brushed DC",
                                                 .meaning = "the amplifier's output rail",
                                                 .required = true}));
  s.add(per_joint_field<AS, &A::current_limit>(
      {.key = "amplifier.current_limit",
       .unit = "A",
       .physical = params::positive(),
       .source = "estimate: about 1.5x the loaded currents found; wrists smaller",
       .meaning = "amplifier current limit",
       .required = true}));
  s.add(per_joint_field<AS, &A::kt>(
      {.key = "motor.kt",
       .unit = "N m/A",
       .physical = params::positive(),
       .source = "J1-J4: top of the Pittman 14201/14203 range 0.033-0.053; J5, J6: estimate (smaller motor)",
       .meaning = "torque constant",
       .required = true}));
  s.add(per_joint_field<AS, &A::kb>({.key = "motor.kb",
                                     .unit = "V s/rad",
                                     .physical = params::positive(),
                                     .source = "= kt in SI units (a DC motor)",
                                     .meaning = "back-EMF constant",
                                     .required = true}));
  s.add(per_joint_field<AS, &A::resistance>(
      {.key = "motor.resistance",
       .unit = "ohm",
       .physical = params::positive(),
       .source = "estimate: peak mechanical power V^2/4R of 50 W / 23 W for motors rated ~30 W / 11 W",
       .meaning = "armature resistance",
       .required = true}));
  s.add(per_joint_field<AS, &A::inductance>({.key = "motor.inductance",
                                             .unit = "H",
                                             .physical = params::positive(),
                                             .source = "estimate: Pittman class 2-4 mH",
                                             .meaning = "armature inductance",
                                             .required = true}));
  s.add(per_joint_field<AS, &A::rotor_inertia>({.key = "motor.rotor_inertia",
                                                .unit = "kg m^2",
                                                .physical = params::positive(),
                                                .source = "Pittman range 1.1e-5..2.1e-5; J1 adds the ball screw",
                                                .meaning = "rotor + encoder disc + first gear stage",
                                                .required = true}));
}

void add_transmission(params::Schema<AS>& s) {
  s.add(per_joint_field<AS, &A::gear_ratio>(
      {.key = "transmission.gear_ratio",
       .unit = "1",
       .physical = params::positive(),
       .source = "motor no-load speed / joint speed limit, rounded",
       .meaning = "motor revolutions per joint revolution (J1: per screw revolution)",
       .required = true}));
  s.add(per_joint_field<AS, &A::screw_lead>({.key = "transmission.screw_lead",
                                             .unit = "m",
                                             .physical = params::positive(),
                                             .source = "estimate: the common 10 mm lead",
                                             .meaning = "slide travel per screw revolution",
                                             .required = true},
                                            prismatic));
  s.add(per_joint_field<AS, &A::backlash>({.key = "transmission.backlash",
                                           .unit = "rad",
                                           .physical = params::non_negative(),
                                           .source = "estimate: of the order of the 0.3 mm repeatability at the reach",
                                           .meaning = "total dead band at the joint",
                                           .unit_prismatic = "m",
                                           .required = true}));
  s.add(per_joint_field<AS, &A::stiffness>(
      {.key = "transmission.stiffness",
       .unit = "N m/rad",
       .physical = params::left_open(0.0, 1e9),
       .source = "estimate: small reducers 2e3-5e3 N m/rad, ball screw ~1e7 N/m; J6 lowered for stability; "
                 "bound: 100x the ball screw, beyond it the fixed physics step cannot integrate the spring",
       .meaning = "transmission stiffness at the joint",
       .unit_prismatic = "N/m",
       .required = true}));
  s.add(per_joint_field<AS, &A::damping>({.key = "transmission.damping",
                                          .unit = "N m s/rad",
                                          .physical = params::non_negative(),
                                          .source = "estimate: about 0.2 of critical",
                                          .meaning = "transmission damping at the joint",
                                          .unit_prismatic = "N s/m",
                                          .required = true}));
}

void add_motor_friction(params::Schema<AS>& s) {
  s.add(per_joint_field<AS, &A::motor_friction, &F::coulomb>({.key = "friction.motor.coulomb",
                                                              .unit = "N m",
                                                              .physical = params::non_negative(),
                                                              .source = "Pittman friction torque 8.5e-3..1.1e-2",
                                                              .meaning = "Coulomb friction on the motor shaft",
                                                              .required = true}));
  s.add(per_joint_field<AS, &A::motor_friction, &F::breakaway>({.key = "friction.motor.breakaway",
                                                                .unit = "N m",
                                                                .physical = params::non_negative(),
                                                                .source = "estimate: 1.3x the Coulomb friction",
                                                                .meaning = "static friction, >= coulomb",
                                                                .required = true}));
  s.add(per_joint_field<AS, &A::motor_friction, &F::stribeck_velocity>({.key = "friction.motor.stribeck_velocity",
                                                                        .unit = "rad/s",
                                                                        .physical = params::positive(),
                                                                        .source = "estimate",
                                                                        .meaning = "speed scale of the Stribeck dip",
                                                                        .required = true}));
  s.add(per_joint_field<AS, &A::motor_friction, &F::viscous>({.key = "friction.motor.viscous",
                                                              .unit = "N m s/rad",
                                                              .physical = params::non_negative(),
                                                              .source = "Pittman 1.1e-5..1.2e-5",
                                                              .meaning = "viscous friction on the motor shaft",
                                                              .required = true}));
}

void add_joint_friction(params::Schema<AS>& s) {
  s.add(per_joint_field<AS, &A::joint_friction, &F::coulomb>(
      {.key = "friction.joint.coulomb",
       .unit = "N m",
       .physical = params::non_negative(),
       .source = "estimate: output bearings and seals; the slide: linear guides",
       .meaning = "Coulomb friction at the joint",
       .unit_prismatic = "N",
       .required = true}));
  s.add(per_joint_field<AS, &A::joint_friction, &F::breakaway>({.key = "friction.joint.breakaway",
                                                                .unit = "N m",
                                                                .physical = params::non_negative(),
                                                                .source = "estimate: 1.3x the Coulomb friction",
                                                                .meaning = "static friction, >= coulomb",
                                                                .unit_prismatic = "N",
                                                                .required = true}));
  s.add(per_joint_field<AS, &A::joint_friction, &F::stribeck_velocity>({.key = "friction.joint.stribeck_velocity",
                                                                        .unit = "rad/s",
                                                                        .physical = params::positive(),
                                                                        .source = "estimate",
                                                                        .meaning = "speed scale of the Stribeck dip",
                                                                        .unit_prismatic = "m/s",
                                                                        .required = true}));
  s.add(per_joint_field<AS, &A::joint_friction, &F::viscous>({.key = "friction.joint.viscous",
                                                              .unit = "N m s/rad",
                                                              .physical = params::non_negative(),
                                                              .source = "estimate (grease)",
                                                              .meaning = "viscous friction at the joint",
                                                              .unit_prismatic = "N s/m",
                                                              .required = true}));
  s.add(per_joint_field<AS, &A::joint_friction, &F::smoothing_velocity>(
      {.key = "friction.joint.smoothing_velocity",
       .unit = "rad/s",
       .physical = params::positive(),
       .source = "chosen for stability of the explicit law (models/README.md section 4), not measured",
       .meaning = "tanh scale of the smooth joint Coulomb law",
       .unit_prismatic = "m/s",
       .required = true}));
}

void add_friction_rules(params::Schema<AS>& s) {
  for (const char* side : {"motor", "joint"}) {
    const bool motor = side[0] == 'm';
    s.constrain({.key = std::string("friction.") + side + ".breakaway",
                 .rule = std::string("must be >= friction.") + side + ".coulomb (static friction)",
                 .holds =
                     [motor](const AS& a, std::size_t j) {
                       const F& f = motor ? a[j].motor_friction : a[j].joint_friction;
                       return f.breakaway >= f.coulomb;
                     },
                 .per_joint = true});
  }
}

void add_encoder(params::Schema<AS>& s) {
  s.add(per_joint_field<AS, &A::encoder_ppr>(
      {.key = "encoder.ppr",
       .unit = "pulses/rev",
       .physical = params::at_least(1),
       .work = params::closed(1, 1e6),
       .source = "RV-M1: 200 PPR waist, shoulder, elbow; 96 PPR wrists; slide: estimate 1000",
       .meaning = "encoder lines per motor revolution",
       .required = true}));
  s.add(per_joint_field<AS, &A::quadrature>({.key = "encoder.quadrature",
                                             .unit = "edges/pulse",
                                             .source = "A/B quadrature counted x4",
                                             .meaning = "edges counted per pulse",
                                             .allowed = kQuadratures,
                                             .required = true}));
}

params::Schema<AS> build() {
  params::Schema<AS> s("actuator parameters", kJointLabels);
  add_amplifier_and_motor(s);
  add_amplifier_mode(s);
  add_transmission(s);
  add_motor_friction(s);
  add_joint_friction(s);
  add_friction_rules(s);
  add_encoder(s);
  return s;
}

}  // namespace

const params::Schema<ActuatorSet>& actuator_schema() {
  static const params::Schema<ActuatorSet> schema = build();
  return schema;
}

}  // namespace armbench::model
