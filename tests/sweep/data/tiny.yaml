# A small sweep for the tests (tests/sweep): 8 points of Case 1 (PID and SOFC, one cycle each, a
# short hold), two learning rates x two plant samples x two noise seeds with encoder noise on.
sweep: tiny
cases:
  - case: ../../../experiments/case1.yaml
    controllers: [pid, sofc]
    set: {controllers.sofc.cycles: 1}
set:
  model.actuators: ../models/rvm1_slide.identified.actuators.yaml   # relative to the case file
  trajectory.hold_s: 0.1
  plant.encoder_noise_counts: 0.5
axes:
  - key: parameters.sofc.gamma
    values: [0.3, 3]
samples:
  count: 2
  seed: 11
  parameters:
    - keys: [plant.actuators.J2.motor.kt, plant.actuators.J3.motor.kt]
      name: kt_J2_J3
      distribution: uniform
      low: 0.9
      high: 1.1
      relative: true
seeds: [1, 2]
