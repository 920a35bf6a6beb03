# Case 3 of the paper: a square of side 100 mm in the workspace, joint references by IK, one
# learning cycle starting from Case 1's learned state; X/Y/Z errors from forward kinematics of the
# measured joints.
case: case3
description: "square of side 100 mm in the plane y = -400 mm, 2 s per side, from Case 1's state"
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
  kind: polyline
  # Vertical plane y = -400 mm; start at the lower corner nearest the rail origin, then
  # +X, +Z, -X, -Z (counter-clockwise seen from the robot's side, -y looking +y).
  corners_mm: [[300, -400, 350], [400, -400, 350], [400, -400, 450], [300, -400, 450]]
  closed: true
  segment_s: 2.0      # rest-to-rest cubic per side: 8 s around the square
  hold_s: 0.5
initial_state_from: case1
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
