# A bad spec for the CLI test: the bounds of the J3 inertia are reversed.
parameters:
  - {keys: [plant.actuators.J3.motor.rotor_inertia], bounds: [3.0e-5, 1.0e-5]}
experiments:
  - {name: c1, case: ../../../experiments/case1.yaml, controller: pid, cycles: 1}
targets:
  - {kind: metric, experiment: c1, channel: J3, metric: rms_error, value: 0.05}
