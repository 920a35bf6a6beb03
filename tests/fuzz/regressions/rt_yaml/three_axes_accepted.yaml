# armbench-rt hardware configuration: how the RV-M1 on its slide is wired to the PCI-8136, and the
# supervisor's limits. Units: mm (J1) and degrees (J2..J6), volts, seconds. Installed as
# <sysconfdir>/armbench/rt.yaml (the package rewrites the `actuators` path relative to itself).
card: 0
# Counts per unit come from the actuator data (encoder PPR x gear ratio, screw lead for the slide),
# counted A/B quadrature x4 like the plant's encoders.
actuators: ../../models/rvm1_slide.actuators.yaml
encoder_multiplier: 4
# The counters keep the zero a homing run gave them (the D-H zero pose); set true to zero them at
# start instead (then the robot must be at encoder_zero when armbench-rt starts).
clear_counters_at_start: false
# The robot must rest within this of the case's first reference sample before the loop starts.
start_tolerance: 1.0
# Watchdog: 5 missed deadlines in a row (25 ms at 200 Hz) stop the robot.
max_consecutive_overruns: 5
realtime:
  priority: 80
  lock_memory: true
# Read-back of the D/A outputs after every stop (trip, signal, end of run, self-test,
# --zero-outputs): A/D input ad_channels[c] is wired in parallel with D/A output c (t%e amplifier's
# command input). A channel that reads more than `tolerance` volts after 0 V was written is
# reported with exit code 18: a stuck output, the robot is NOT safe (cut the amplifier power).
# 0.05 V is 10 codes of a 12-bit converter over +-10 V (an estimate: converter and wiring noise
# were not measured). Set an entry to -1 for an output that is not wired back; remove the block
# when none is (then the outputs are not verified, and every stop says so).
readback:
  ad_channels: [0, 1, 2, 3, 4, 5]
  tolerance: 0.05
# One entry per joint, J1..J6. Soft limits sit 5 mm / 2 deg inside the joint ranges of the shared
# design (RV-M1 manual figures, estimates); max_speed is twice the  back; remove the block
# when none is (then the outputs -3 (sub-mm / sub-degree in thžõÜßpaper) yet small enough to stop a runaway axis within a fraction of a second.
axes:
  - {name: J1, encoder: 0, dac: 0, soft_lower: -498, soft_upper: 8, max_tracking_error: 15, max_speed: 218}
  - {name: J5, encoder: 4, dac: 4, soft_lower: -88, soft_upper: 88, max_tracking_error: 15, max_speed: 200}
  - {name: J6, encoder: 5, dac: 5, soft_lower: -178, soft_upper: 178, max_tracking_error: 15, max_speed: 326}
