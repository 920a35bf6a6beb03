# The plant of the virtual PCI-8136 that recorded rt_case1_pid_c1.csv: the committed model with
# J2 rotor inertia 1.6e-5 (nominal 2.1e-5), J3 rotor inertia 1.4e-5 (2.1e-5) and J3 resistance 3.3
# ohm (2.9). Kept to check what `armbench identify j3_drive.yaml` finds; the identification itself
# starts from models/rvm1_slide.actuators.yaml and never reads this file.
actuators:
  J1:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 4, mode: voltage, current_bandwidth: 1000, velocity_gain: 50, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.053, kb: 0.053, resistance: 2.9, inductance: 0.0026, rotor_inertia: 8.7e-05}
    transmission: {gear_ratio: 1, screw_lead: 0.01, backlash: 1e-05, stiffness: 1e+07, damping: 5900}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 2, breakaway: 2.6, stribeck_velocity: 0.002, viscous: 20, smoothing_velocity: 2e-04}
    encoder: {ppr: 1000, quadrature: 4}
  J2:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 4, mode: voltage, current_bandwidth: 1000, velocity_gain: 50, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.053, kb: 0.053, resistance: 2.9, inductance: 0.0026, rotor_inertia: 1.6e-05}
    transmission: {gear_ratio: 216, backlash: 0.0005236, stiffness: 5000, damping: 15}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.03}
    encoder: {ppr: 200, quadrature: 4}
  J3:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 4, mode: voltage, current_bandwidth: 1000, velocity_gain: 50, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.053, kb: 0.053, resistance: 3.3, inductance: 0.0026, rotor_inertia: 1.4e-05}
    transmission: {gear_ratio: 360, backlash: 0.0005236, stiffness: 5000, damping: 20}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.01}
    encoder: {ppr: 200, quadrature: 4}
  J4:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 4, mode: voltage, current_bandwidth: 1000, velocity_gain: 50, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.053, kb: 0.053, resistance: 2.9, inductance: 0.0026, rotor_inertia: 2.1e-05}
    transmission: {gear_ratio: 238, backlash: 0.0006981, stiffness: 5000, damping: 7.5}
    friction:
      motor: {coulomb: 0.011, breakaway: 0.0143, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.01}
    encoder: {ppr: 200, quadrature: 4}
  J5:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 3, mode: voltage, current_bandwidth: 1000, velocity_gain: 50, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.04, kb: 0.04, resistance: 6.2, inductance: 0.0035, rotor_inertia: 1.1e-05}
    transmission: {gear_ratio: 344, backlash: 0.0008727, stiffness: 2000, damping: 1.7}
    friction:
      motor: {coulomb: 0.0085, breakaway: 0.011, stribeck_velocity: 5, viscous: 1.1e-05}
      joint: {coulomb: 0.1, breakaway: 0.13, stribeck_velocity: 0.02, viscous: 0.05, smoothing_velocity: 0.02}
    encoder: {ppr: 96, quadrature: 4}
  J6:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 3, mode: voltage, current_bandwidth: 1000, velocity_gain: 50, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.04, kb: 0.04, resistance: 6.2, inductance: 0.0035, rotor_inertia: 1.1e-05}
    transmission: {gear_ratio: 211, backlash: 0.0008727, stiffness: 400, damping: 0.17}
    friction:
      motor: {coulomb: 0.0085, breakaway: 0.011, stribeck_velocity: 5, viscous: 1.1e-05}
      joint: {coulomb: 0.05, breakaway: 0.065, stribeck_velocity: 0.02, viscous: 0.02, smoothing_velocity: 0.15}
    encoder: {ppr: 96, quadrature: 4}
