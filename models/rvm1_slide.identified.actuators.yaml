# Drive trains identified by `armbench identify experiments/identify/paper_sofc.yaml` (issue 11) from the
# nominal model rvm1_slide.actuators.yaml; models/identification/report.md says what the data determined.
actuators:
  J1:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 11.270348707749825, mode: velocity, current_bandwidth: 1000, velocity_gain: 81.9694013493318, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.04904878942096641, kb: 0.04904878942096641, resistance: 1.5979951594311537, inductance: 0.0026, rotor_inertia: 8.11599528051838e-05}
    transmission: {gear_ratio: 1, screw_lead: 0.009070013342026798, backlash: 1e-05, stiffness: 1e+07, damping: 5900}
    friction:
      motor: {coulomb: 0.010254525761097612, breakaway: 0.013330883489426897, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 2, breakaway: 2.6, stribeck_velocity: 0.002, viscous: 20, smoothing_velocity: 2e-04}
    encoder: {ppr: 1000, quadrature: 4}
  J2:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 4, mode: velocity, current_bandwidth: 1000, velocity_gain: 56.21904139342275, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.04904878942096641, kb: 0.04904878942096641, resistance: 1.5979951594311537, inductance: 0.0026, rotor_inertia: 1.5340704908636777e-05}
    transmission: {gear_ratio: 216, backlash: 0.0007393806031092312, stiffness: 5000, damping: 15}
    friction:
      motor: {coulomb: 0.010254525761097612, breakaway: 0.013330883489426897, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.03}
    encoder: {ppr: 200, quadrature: 4}
  J3:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 4, mode: velocity, current_bandwidth: 1000, velocity_gain: 76.17219175325184, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.04904878942096641, kb: 0.04904878942096641, resistance: 1.5979951594311537, inductance: 0.0026, rotor_inertia: 1.5340704908636777e-05}
    transmission: {gear_ratio: 360, backlash: 0.0007393806031092312, stiffness: 5000, damping: 20}
    friction:
      motor: {coulomb: 0.010254525761097612, breakaway: 0.013330883489426897, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.01}
    encoder: {ppr: 200, quadrature: 4}
  J4:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 4, mode: velocity, current_bandwidth: 1000, velocity_gain: 65.73600447873999, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.04904878942096641, kb: 0.04904878942096641, resistance: 1.5979951594311537, inductance: 0.0026, rotor_inertia: 1.5340704908636777e-05}
    transmission: {gear_ratio: 238, backlash: 0.000985793733824588, stiffness: 5000, damping: 7.5}
    friction:
      motor: {coulomb: 0.010254525761097612, breakaway: 0.013330883489426897, stribeck_velocity: 5, viscous: 1.2e-05}
      joint: {coulomb: 0.3, breakaway: 0.39, stribeck_velocity: 0.02, viscous: 0.2, smoothing_velocity: 0.01}
    encoder: {ppr: 200, quadrature: 4}
  J5:
    amplifier: {command_limit: 10, gain: 2.4, supply_voltage: 24, current_limit: 3, mode: voltage, current_bandwidth: 1000, velocity_gain: 5.3888457707600566, tach_bandwidth: 500, ir_compensation: 0}
    motor: {kt: 0.04, kb: 0.04, resistance: 3.6337310252814854, inductance: 0.0035, rotor_inertia: 1.1e-05}
    transmission: {gear_ratio: 344, backlash: 0.0016065114524610941, stiffness: 2000, damping: 1.7}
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
