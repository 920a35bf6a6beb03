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
parameters: {}
controllers:
  flc: {}
  pid: {}
  sofc: {}
  sfrbfnc: {}
  hfnc: {}
