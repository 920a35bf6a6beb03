# Drive trains of the RV-M1 on its slide, SI units (V, A, ohm, H, kg m^2, N m, rad, m, s).
# Every number is documented with its source or "estimate" + reasoning in models/README.md.
# Chain per joint: command (+-command_limit V, the PCI-8136 D/A range) -> amplifier (gain, supply
# rail, current limit) -> brushed DC motor -> gearbox (J1: gear_ratio then ball screw of lead
# screw_lead) with a backlash dead band and a stiff damped transmission -> joint.
# backlash, stiffness, damping and joint friction are at the joint (rad or m); motor friction at the
# motor shaft (N m, rad/s). The encoder sits on the motor shaft (backlash is not seen).
actuators:
  J1:  # slide: 30 W class motor on a 10 mm lead ball screw
    amplifier: {command_limit: 10.0, gain: 2.4, supply_voltage: 24.0, current_limit: 4.0}
    motor: {kt: 0.053, kb: 0.053, resistance: 2.9, inductance: 2.6e-3, rotor_inertia: 8.7e-5}
    transmission: {gear_ratio: 1.0, screw_lead: 0.010, backlash: 1.0e-5, stiffness: 1.0e7, damping: 5900.0}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5.0, viscous: 1.2e-5}
      joint: {coulomb: 2.0, breakaway: 2.6, stribeck_velocity: 0.002, viscous: 20.0, smoothing_velocity: 2.0e-4}
    encoder: {ppr: 1000, quadrature: 4}
  J2:  # waist
    amplifier: {command_limit: 10.0, gain: 2.4, supply_voltage: 24.0, current_limit: 4.0}
    motor: {kt: 0.053, kb: 0.053, resistance: 2.9, inductance: 2.6e-3, rotor_inertia: 2.1e-5}
    transmission: {gear_ratio: 216.0, backlash: 5.236e-4, stiffness: 5000.0, damping: 15.0}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5.0, viscous: 1.2e-5}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.03}
    encoder: {ppr: 200, quadrature: 4}
  J3:  # shoulder
    amplifier: {command_limit: 10.0, gain: 2.4, supply_voltage: 24.0, current_limit: 4.0}
    motor: {kt: 0.053, kb: 0.053, resistance: 2.9, inductance: 2.6e-3, rotor_inertia: 2.1e-5}
    transmission: {gear_ratio: 360.0, backlash: 5.236e-4, stiffness: 5000.0, damping: 20.0}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5.0, viscous: 1.2e-5}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.01}
    encoder: {ppr: 200, quadrature: 4}
  J4:  # elbow
    amplifier: {command_limit: 10.0, gain: 2.4, supply_voltage: 24.0, current_limit: 4.0}
    motor: {kt: 0.053, kb: 0.053, resistance: 2.9, inductance: 2.6e-3, rotor_inertia: 2.1e-5}
    transmission: {gear_ratio: 238.0, backlash: 6.981e-4, stiffness: 5000.0, damping: 7.5}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5.0, viscous: 1.2e-5}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.01}
    encoder: {ppr: 200, quadrature: 4}
  J5:  # wrist pitch: 11 W class motor
    amplifier: {command_limit: 10.0, gain: 2.4, supply_voltage: 24.0, current_limit: 3.0}
    motor: {kt: 0.040, kb: 0.040, resistance: 6.2, inductance: 3.5e-3, rotor_inertia: 1.1e-5}
    transmission: {gear_ratio: 344.0, backlash: 8.727e-4, stiffness: 2000.0, damping: 1.7}
    friction:
      motor: {coulomb: 0.0085, breakaway: 0.011, stribeck_velocity: 5.0, viscous: 1.1e-5}
      joint: {coulomb: 0.1, breakaway: 0.13, stribeck_velocity: 0.02, viscous: 0.05, smoothing_velocity: 0.02}
    encoder: {ppr: 96, quadrature: 4}
  J6:  # wrist roll: 11 W class motor
    amplifier: {command_limit: 10.0, gain: 2.4, supply_voltage: 24.0, current_limit: 3.0}
    motor: {kt: 0.040, kb: 0.040, resistance: 6.2, inductance: 3.5e-3, rotor_inertia: 1.1e-5}
    transmission: {gear_ratio: 211.0, backlash: 8.727e-4, stiffness: 400.0, damping: 0.17}
    friction:
      motor: {coulomb: 0.0085, breakaway: 0.011, stribeck_velocity: 5.0, viscous: 1.1e-5}
      joint: {coulomb: 0.05, breakaway: 0.065, stribeck_velocity: 0.02, viscous: 0.02, smoothing_velocity: 0.15}
    encoder: {ppr: 96, quadrature: 4}
