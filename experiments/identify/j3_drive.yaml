# The README's example: fit the J2 and J3 drives of the nominal model to a recorded run.
# The recording (recorded/rt_case1_pid_c1.csv, columns t and J2/J3 ref, meas, err, u) is Case 1
# under PID on armbench-rt with the virtual PCI-8136, in real time, whose plant
# (recorded/card.actuators.yaml) has other J2/J3 rotor inertias and another J3 armature resistance
# than models/rvm1_slide.actuators.yaml. The fit starts from the committed model.
# Run: build/release/armbench identify experiments/identify/j3_drive.yaml --out /tmp/j3_drive
#      scripts/plot --identify /tmp/j3_drive
parameters:
  - {name: J2 rotor inertia, keys: [plant.actuators.J2.motor.rotor_inertia], bounds: [1.0e-5, 3.0e-5], scale: log}
  - {name: J3 rotor inertia, keys: [plant.actuators.J3.motor.rotor_inertia], bounds: [1.0e-5, 3.0e-5], scale: log}
  - {name: J3 resistance, keys: [plant.actuators.J3.motor.resistance], bounds: [2.0, 4.5], scale: log}
  # The recording does not say what the J3 amplifier regulates: let the fit choose.
  - {name: J3 amplifier mode, keys: [plant.actuators.J3.amplifier.mode], choices: [voltage, velocity]}
experiments:
  - {name: case1_pid, case: ../case1.yaml, controller: pid, cycles: 1}
targets:
  # Weights 1 / (one encoder count)^2 (0.00208 deg on J2, 0.00125 deg on J3): the objective is in counts^2.
  - kind: timeseries
    experiment: case1_pid
    file: recorded/rt_case1_pid_c1.csv
    channels: {J2_err: 2.3e5, J3_err: 6.4e5}
optimizer: {seed: 1, design: 12, starts: 1, local: bobyqa, local_evaluations: 60}
# Determined: a 5 % change, the others re-fitted, moves the fit by one encoder count RMS or more.
identifiability: {relative_change: 0.05, min_increase: 1.0}
