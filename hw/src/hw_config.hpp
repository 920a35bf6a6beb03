#pragma once
// The hardware configuration of armbench-rt (installed as /etc/armbench/rt.yaml): how the robot is
// wired to the PCI-8136 and the supervisor's limits. Strict YAML (unknown keys, wrong types, NaN
// are ConfigErrors naming file, line, field, value).
//
// Inputs : the YAML file.
// Outputs: HwConfig. Units: mm (J1) / degrees, volts, seconds.
//
//   card                      card number (0..3)
//   actuators                 optional actuator YAML (models/rvm1_slide.actuators.yaml): an axis
//                             without counts_per_unit gets it from the motor encoder's PPR, the
//                             gear ratio (and screw lead for J1) there, scaled to encoder_multiplier
//   encoder_multiplier        1, 2 or 4 (A/B quadrature x1/x2/x4; default 4)
//   clear_counters_at_start   _8136_P_Clear every counter at start (default false: the counters
//                             keep the zero a homing run gave them)
//   start_tolerance           |measured - first reference| allowed at start, per axis or one value
//   max_consecutive_overruns  watchdog: trip after this many overruns in a row (default 5)
//   realtime: {priority, lock_memory}   SCHED_FIFO priority (1..99; default 80), mlockall
//   readback: {ad_channels, tolerance}  read-back of the D/A outputs after every stop: A/D input
//                             ad_channels[c] is wired to D/A output c (6 entries, -1 = not wired);
//                             a wired channel reading more than `tolerance` volts (default 0.05)
//                             from 0 V after 0 V was written is reported (exit 18). Absent: no
//                             read-back (the outputs are then not verified, and every stop says so)
//   axes: one entry per joint J1..J6, in joint order:
//     encoder, dac            card channels (0..5)
//     counts_per_unit         counter counts per mm / degree at the configured multiplier
//                             (optional when `actuators` is given)
//     encoder_zero            joint position (mm / deg) at which the counter reads 0
//     volt_sign               +1 or -1: amplifier wiring (positive volts -> positive motion is +1)
//     soft_lower, soft_upper  soft joint limits (trip outside)
//     max_tracking_error      trip when |reference - measured| exceeds it
//     max_speed               encoder-jump check: a change faster than this (units/s) is a jump
#include <cstddef>
#include <string>
#include <vector>

#include "common/strict_yaml.hpp"

namespace armbench::hw {

struct AxisConfig {
  std::string name;
  int encoder = 0;
  int dac = 0;
  double counts_per_unit = 1.0;
  double encoder_zero = 0.0;
  double volt_sign = 1.0;
  double soft_lower = -1e9, soft_upper = 1e9;
  double max_tracking_error = 1e9;
  double max_speed = 1e9;
  double start_tolerance = 1e9;
};

struct HwConfig {
  std::string source_file;
  std::string actuators;  ///< resolved path, empty when not given
  int card = 0;
  int encoder_multiplier = 4;
  bool clear_counters_at_start = false;
  int max_consecutive_overruns = 5;
  int rt_priority = 80;
  bool lock_memory = true;
  std::vector<int> readback_ad;      ///< per D/A channel 0..5 the A/D input wired to it, -1: none; empty: no read-back
  double readback_tolerance = 0.05;  ///< V
  std::vector<AxisConfig> axes;
};

HwConfig load_hw_config(const std::string& path);
/// The same from the document `root` of the file `path` (armbench-rt's --set rt.* edits it first: rt_overrides.hpp).
HwConfig read_hw_config(const YamlNode& root, const std::string& path);

}  // namespace armbench::hw
