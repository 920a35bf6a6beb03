# Monte Carlo over the plant (issue 14): 200 drive trains drawn over the documented uncertainty of
# the estimated parameters (models/README.md, "Bounds of the identification": the ranges written
# down before the fit, each with its source or reasoning), uniform within each range and tied as
# the identification ties them (one motor type for J1-J4); the amplifier modes stay those of the
# identified model results/ is made on. Every controller runs Case 1 on its plant (to learn, as
# the paper's protocol does), then Cases 2 and 3 from that state.
#   build/release/armbench sweep experiments/sweeps/montecarlo.yaml --out results/sweeps/montecarlo --force
#   scripts/plot --sweep results/sweeps/montecarlo
sweep: montecarlo
description: "200 plants over the documented parameter uncertainty, all controllers, Cases 1 -> 2, 3"
cases:
  - case: ../case1.yaml
  - case: ../case2.yaml
  - case: ../case3.yaml
set:
  model.actuators: ../models/rvm1_slide.identified.actuators.yaml
samples:
  count: 200
  seed: 2012
  parameters:
    - name: kt_kb_J1_J4                  # Pittman 14201/14203 range (docs/references.md section 3)
      keys: [plant.actuators.J1.motor.kt, plant.actuators.J1.motor.kb, plant.actuators.J2.motor.kt,
             plant.actuators.J2.motor.kb, plant.actuators.J3.motor.kt, plant.actuators.J3.motor.kb,
             plant.actuators.J4.motor.kt, plant.actuators.J4.motor.kb]
      distribution: uniform
      low: 0.033
      high: 0.053
    - name: resistance_J1_J4             # nominal 2.9 ohm +-50 % (estimate)
      keys: [plant.actuators.J1.motor.resistance, plant.actuators.J2.motor.resistance,
             plant.actuators.J3.motor.resistance, plant.actuators.J4.motor.resistance]
      distribution: uniform
      low: 1.45
      high: 4.35
    - name: resistance_J5                # nominal 6.2 ohm +-50 % (estimate)
      key: plant.actuators.J5.motor.resistance
      distribution: uniform
      low: 3.1
      high: 9.3
    - name: rotor_inertia_J1             # Pittman range plus the ball screw
      key: plant.actuators.J1.motor.rotor_inertia
      distribution: uniform
      low: 7.7e-5
      high: 8.7e-5
    - name: rotor_inertia_J2_J4          # Pittman range
      keys: [plant.actuators.J2.motor.rotor_inertia, plant.actuators.J3.motor.rotor_inertia,
             plant.actuators.J4.motor.rotor_inertia]
      distribution: uniform
      low: 1.1e-5
      high: 2.1e-5
    - name: current_limit_J1             # a 30 W amplifier .. a 100-200 W one (estimate)
      key: plant.actuators.J1.amplifier.current_limit
      distribution: uniform
      low: 2
      high: 20
    - name: screw_lead_J1                # standard leads 5..20 mm
      key: plant.actuators.J1.transmission.screw_lead
      distribution: uniform
      low: 0.005
      high: 0.020
    - name: backlash_J2_J4               # none .. twice the nominal 0.03 deg
      keys: [plant.actuators.J2.transmission.backlash, plant.actuators.J3.transmission.backlash,
             plant.actuators.J4.transmission.backlash]
      distribution: uniform
      low: 0
      high: 1.05e-3
    - name: backlash_J5                  # none .. twice the nominal 0.05 deg
      key: plant.actuators.J5.transmission.backlash
      distribution: uniform
      low: 0
      high: 1.75e-3
    - name: motor_coulomb_J1_J4          # Pittman friction torque range
      keys: [plant.actuators.J1.friction.motor.coulomb, plant.actuators.J2.friction.motor.coulomb,
             plant.actuators.J3.friction.motor.coulomb, plant.actuators.J4.friction.motor.coulomb]
      distribution: uniform
      low: 8.5e-3
      high: 1.1e-2
    - name: velocity_gain_J1_J4          # a stable tachometer loop: 5..100 (estimate)
      keys: [plant.actuators.J1.amplifier.velocity_gain, plant.actuators.J2.amplifier.velocity_gain,
             plant.actuators.J3.amplifier.velocity_gain, plant.actuators.J4.amplifier.velocity_gain]
      distribution: uniform
      low: 5
      high: 100
