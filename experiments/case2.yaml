# Case 2 of the paper: point-to-point motion in the workspace from (300, -240, 300) mm to
# (500, -480, 570) mm within 2.5 s, then hold 2.5 s; one learning cycle starting from what each
# controller learned in Case 1.
case: case2
description: "point to point (300,-240,300) -> (500,-480,570) mm in 2.5 s, hold 2.5 s, from Case 1's state"
model:
  urdf: ../models/rvm1_slide.urdf
  actuators: ../models/rvm1_slide.actuators.yaml
plant:
  physics_dt: 0.0005
  friction: true
  gravity: true
  encoder_noise_counts: 0.0
control_rate_hz: 200
seed: 1
trajectory:
  kind: point_to_point
  start_mm: [300, -240, 300]
  end_mm: [500, -480, 570]
  move_s: 2.5
  hold_s: 2.5
  interpolation: joint_cubic   # IK of both points, rest-to-rest cubic per joint (README.md)
initial_state_from: case1      # <results>/case1/learned_<controller>.txt
cycles: 1
# Our reading of eq. (15) with Table 2 (experiments/README.md, "The error-change reading"):
# ec enters the fuzzy universe as a rate, ec/T, so beta^2/beta^1 is an integral time in seconds
# (J3: 16 ms, J2: 50 ms, J4/J5: 0.2 s). Read per sample, the same table is a PI whose integral
# time is a fraction of one sample, and every fuzzy controller limit-cycles (committed numbers in
# results/README.md). Set error_change_per_second: false for the literal reading.
parameters:
  flc: {error_change_per_second: true}
  # The RBFN's readings (docs/readings.md, decided once for all cases by its protocol): inputs in
  # SI units (R6); and, since no reading the text allows keeps the network healthy on Case 1, our
  # three changes of protocol step 4: LM trains only the output weights, mu never below mu_0 = 0.01,
  # the residual is the fuzzy error sat(beta^1 e) (R7, R8, R11). One key each restores the paper's.
  rbfn: {input_units: si, residual: fuzzy, train: weights, mu_min: 0.01}
controllers:
  flc: {}
  pid: {}
  sofc: {}
  sfrbfnc: {}
  hfnc: {}
