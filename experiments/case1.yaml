# Case 1 of the paper: joint-space trajectory planning. A cubic through five desired positions on
# a sinusoidal curve for every controlled joint, repeated over learning cycles from the same start,
# carrying the learned state (README.md explains every choice).
case: case1
description: "joint-space cubic through five points on one sine period (J1..J5), learning cycles"
model:
  urdf: ../models/rvm1_slide.urdf
  actuators: ../models/rvm1_slide.actuators.yaml
plant:
  physics_dt: 0.0005          # s, 10 physics steps per control sample
  friction: true
  gravity: true
  encoder_noise_counts: 0.0   # quantization only (the paper's encoders)
control_rate_hz: 200          # paper section 4
seed: 1
trajectory:
  kind: joint_sine
  centre_tool_mm: [400, -400, 400]   # centre pose = IK of a mid-workspace tool point
  amplitude: [40, 15, 15, 10, 15, 0] # J1 mm, J2..J6 deg (J6 wrist roll held still)
  period_s: 4.0
  hold_s: 0.5                        # rest at the centre pose after the motion
cycles: 1                            # baselines without learning: one cycle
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
  sofc: {cycles: 5, long_run_cycles: 10}      # the paper: five learning cycles
  sfrbfnc: {cycles: 2, long_run_cycles: 10}   # the paper: two learning cycles
  hfnc: {cycles: 5, long_run_cycles: 10}      # HFNC [16] needed four online cycles after one offline
