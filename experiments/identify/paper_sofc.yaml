# Identification of the drive trains against the paper's published SOFC results (issue 11 items 3-4;
# the identified model is models/rvm1_slide.identified.actuators.yaml, its report
# models/identification/). Targets: the SOFC max and RMS errors of the paper's Table 3 (Case 1
# after five learning cycles) and of Cases 2 and 3, which start from the state Case 1 learned,
# exactly as `armbench reproduce` chains them. The published values are the ones
# src/experiment/paper_comparison.cpp carries (paper_results()). Residual per target: ln(ours / paper).
# No SFRBFNC number enters: SFRBFNC is held out and predicted on the identified model.
# Parameter bounds: models/README.md section 3, "Identification bounds" (each bound's source or
# "estimate" with its reasoning), fixed before the fit was run.
# Run: build/release/armbench identify experiments/identify/paper_sofc.yaml --out /tmp/paper_sofc
parameters:
  # The amplifier mode: one tied choice for the four 30 W class drives (one amplifier type for one
  # motor type), a separate one for the 11 W wrist drive. Current mode is left out (budget: every
  # choice multiplies the search; the lead's velocity-mode prototype and the nominal voltage mode
  # are the two candidates with evidence).
  - name: amplifier mode (J1-J4)
    keys: [plant.actuators.J1.amplifier.mode, plant.actuators.J2.amplifier.mode, plant.actuators.J3.amplifier.mode,
           plant.actuators.J4.amplifier.mode]
    choices: [voltage, velocity]
  - name: amplifier mode (J5)
    keys: [plant.actuators.J5.amplifier.mode]
    choices: [voltage, velocity]
  # Velocity-loop gain G / kb per joint (used in velocity mode only): 5..100, see models/README.md.
  - name: J1 velocity-loop gain
    keys: [plant.actuators.J1.amplifier.velocity_gain]
    bounds: [5.0, 100.0]
    scale: log
  - name: J2 velocity-loop gain
    keys: [plant.actuators.J2.amplifier.velocity_gain]
    bounds: [5.0, 100.0]
    scale: log
  - name: J3 velocity-loop gain
    keys: [plant.actuators.J3.amplifier.velocity_gain]
    bounds: [5.0, 100.0]
    scale: log
  - name: J4 velocity-loop gain
    keys: [plant.actuators.J4.amplifier.velocity_gain]
    bounds: [5.0, 100.0]
    scale: log
  - name: J5 velocity-loop gain
    keys: [plant.actuators.J5.amplifier.velocity_gain]
    bounds: [5.0, 100.0]
    scale: log
  - name: J1 rotor + screw inertia
    keys: [plant.actuators.J1.motor.rotor_inertia]
    bounds: [7.7e-5, 8.7e-5]
    scale: log
  - name: J2-J4 rotor inertia
    keys: [plant.actuators.J2.motor.rotor_inertia, plant.actuators.J3.motor.rotor_inertia,
           plant.actuators.J4.motor.rotor_inertia]
    bounds: [1.1e-5, 2.1e-5]
    scale: log
  - name: J1-J4 torque constant (kb tied)
    keys: [plant.actuators.J1.motor.kt, plant.actuators.J1.motor.kb, plant.actuators.J2.motor.kt,
           plant.actuators.J2.motor.kb, plant.actuators.J3.motor.kt, plant.actuators.J3.motor.kb,
           plant.actuators.J4.motor.kt, plant.actuators.J4.motor.kb]
    tie: proportional
    bounds: [0.033, 0.053]
  - name: J1-J4 armature resistance
    keys: [plant.actuators.J1.motor.resistance, plant.actuators.J2.motor.resistance,
           plant.actuators.J3.motor.resistance, plant.actuators.J4.motor.resistance]
    bounds: [1.45, 4.35]
    scale: log
  - name: J5 armature resistance
    keys: [plant.actuators.J5.motor.resistance]
    bounds: [3.1, 9.3]
    scale: log
  - name: slide current limit
    keys: [plant.actuators.J1.amplifier.current_limit]
    bounds: [2.0, 20.0]
    scale: log
  - name: slide screw lead
    keys: [plant.actuators.J1.transmission.screw_lead]
    bounds: [0.005, 0.020]
    scale: log
  - name: J2-J4 backlash (J4 ratio kept)
    keys: [plant.actuators.J2.transmission.backlash, plant.actuators.J3.transmission.backlash,
           plant.actuators.J4.transmission.backlash]
    tie: proportional
    bounds: [0.0, 1.05e-3]
  - name: J5 backlash
    keys: [plant.actuators.J5.transmission.backlash]
    bounds: [0.0, 1.75e-3]
  - name: motor friction level (J1-J4; breakaway tied)
    keys: [plant.actuators.J1.friction.motor.coulomb, plant.actuators.J1.friction.motor.breakaway,
           plant.actuators.J2.friction.motor.coulomb, plant.actuators.J2.friction.motor.breakaway,
           plant.actuators.J3.friction.motor.coulomb, plant.actuators.J3.friction.motor.breakaway,
           plant.actuators.J4.friction.motor.coulomb, plant.actuators.J4.friction.motor.breakaway]
    tie: proportional
    bounds: [0.0085, 0.011]
experiments:
  - {name: case1_sofc, case: ../case1.yaml, controller: sofc, cycles: 5}
  - {name: case2_sofc, case: ../case2.yaml, controller: sofc, initial_state_from: case1_sofc}
  - {name: case3_sofc, case: ../case3.yaml, controller: sofc, initial_state_from: case1_sofc}
targets:
  - {kind: metric, experiment: case1_sofc, cycle: 5, channel: J3, metric: max_abs_error, value: 0.0781}
  - {kind: metric, experiment: case1_sofc, cycle: 5, channel: J3, metric: rms_error, value: 0.0215}
  - {kind: metric, experiment: case2_sofc, channel: J1, metric: max_abs_error, value: 0.0171}
  - {kind: metric, experiment: case2_sofc, channel: J1, metric: rms_error, value: 0.0095}
  - {kind: metric, experiment: case2_sofc, channel: J2, metric: max_abs_error, value: 0.0614}
  - {kind: metric, experiment: case2_sofc, channel: J2, metric: rms_error, value: 0.0167}
  - {kind: metric, experiment: case3_sofc, channel: J4, metric: max_abs_error, value: 0.2485}
  - {kind: metric, experiment: case3_sofc, channel: J4, metric: rms_error, value: 0.0480}
  - {kind: metric, experiment: case3_sofc, channel: J5, metric: max_abs_error, value: 0.2998}
  - {kind: metric, experiment: case3_sofc, channel: J5, metric: rms_error, value: 0.0629}
  - {kind: metric, experiment: case3_sofc, channel: X, metric: max_abs_error, value: 1.1508}
  - {kind: metric, experiment: case3_sofc, channel: X, metric: rms_error, value: 0.2012}
  - {kind: metric, experiment: case3_sofc, channel: Y, metric: max_abs_error, value: 0.3418}
  - {kind: metric, experiment: case3_sofc, channel: Y, metric: rms_error, value: 0.0525}
  - {kind: metric, experiment: case3_sofc, channel: Z, metric: max_abs_error, value: 1.2507}
  - {kind: metric, experiment: case3_sofc, channel: Z, metric: rms_error, value: 0.1680}
# Budget (2 cores shared with other work, ~0.4 s CPU per evaluation): 4 mode combinations x
# (12 design points + 220 BOBYQA evaluations from the best one), then 2n sensitivity evaluations.
optimizer: {seed: 1, design: 12, starts: 1, local: bobyqa, local_evaluations: 220}
# A 5 % parameter change counts as determined when, the others re-fitted, it moves the log
# residuals by 3 % RMS over the 16 targets (sum of squares 16 x 0.03^2 = 0.0144).
identifiability: {relative_change: 0.05, min_increase: 0.0144}
