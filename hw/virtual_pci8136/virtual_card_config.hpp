#pragma once
// Configuration of the virtual PCI-8136, read from the YAML file named by the environment variable
// ARMBENCH_VPCI8136_CONFIG (absent: the defaults below). It is the only way a test influences the
// virtual card: armbench-rt itself sees nothing but the vendor C API.
//
// Inputs : the YAML file (strict: unknown keys, wrong types, NaN are ConfigErrors).
// Outputs: VirtualCardConfig (robot files and start pose, card presence and init error codes,
//          D/A resolution, switch geometry, fault injections, an optional D/A write log).
//
// Keys (relative paths are relative to the config file's directory):
//   urdf, actuators        robot model files (default: models/rvm1_slide.* in the share directory
//                          beside the program (<bindir>/../share/armbench), else in the working
//                          directory, else in the configured install directory)
//   physics_dt             plant step, s (default 5e-4)
//   initial_position       6 values, mm / deg: the pose the simulated robot rests at on power-up
//   friction, gravity      plant options (default true)
//   encoder_noise_counts   plant option (default 0)
//   cards                  number of cards found by _8136_Initial (0 = "no card present")
//   initial_error          code _8136_Initial returns (default 0); also a_initial_error, p_initial_error
//   a_initial_delay        seconds _8136_A_Initial takes (the real card took about 1.9 s; default 0)
//   a_initial_keeps_outputs  _8136_A_Initial leaves the D/A outputs where they were instead of
//                          setting them to 0 V (default false; true models a card whose
//                          initialisation does not reset its converters: the cautious reading)
//   da_bits                D/A converter resolution (default 12: an estimate, the data sheet
//                          figure was not found; 12 bit over +-10 V gives 4.88 mV per code)
//   origin_width           half-width of the origin switch around the D-H zero, mm / deg (default 0.5)
//   limit_margin           end-limit switches close this far inside the range ends (default 0.5)
//   alarm_current_limit_time  the amplifier alarm (ALM) latches when an amplifier has been in its
//                          current limit continuously this long, s (default 0 = off; an overload
//                          alarm of this kind trips after about a second on typical servo
//                          amplifiers: an estimate, no RV-M1 amplifier data was found)
//   write_log              CSV file receiving every D/A write and every fault activation
//   outputs_file           the D/A output registers in a file that outlives the process
//                          (output_registers.hpp): what the outputs were when the program died
//   ad_loopback            A/D input c reads D/A output c (default true: the read-back wiring
//                          hw/config/rt.yaml assumes); false: the A/D inputs read 0 V
//   faults                 list of {kind, t, ...} activated at card time t (s since _8136_Initial):
//       limit_switch {axis, side: plus|minus}   forces a +EL / -EL input active
//       alarm        {}                          forces the ALM input active
//       encoder_jump {axis, counts}              adds `counts` to that counter once
//       stuck_output {channel, volts}            the D/A channel holds `volts` whatever is written
//       delay        {seconds}                   every _8136_D_InputA call then sleeps `seconds`
//       stall        {seconds}                   the next _8136_D_InputA call sleeps `seconds`,
//                                                once (a stall of the machine, the robot moving on)
//       crash        {signal: SEGV|ABRT|FPE|BUS}  the I/O call raises the signal (test only: the
//                                                program's crash handler must set 0 V)
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "virtual_pci8136/simulated_robot.hpp"

namespace armbench::hw {

struct FaultInjection {
  enum class Kind { LimitSwitch, Alarm, EncoderJump, StuckOutput, Delay, Stall, Crash } kind = Kind::Alarm;
  double t = 0.0;           ///< card seconds since _8136_Initial
  int axis = 0;             ///< limit_switch, encoder_jump
  bool plus_side = true;    ///< limit_switch
  std::int64_t counts = 0;  ///< encoder_jump
  int channel = 0;          ///< stuck_output
  double volts = 0.0;       ///< stuck_output
  double seconds = 0.0;     ///< delay, stall
  int signal = 0;           ///< crash: SIGSEGV, SIGABRT, SIGFPE or SIGBUS
};

const char* to_string(FaultInjection::Kind kind);

struct VirtualCardConfig {
  std::string urdf;
  std::string actuators;
  double physics_dt = 5e-4;
  std::array<double, kCardAxes> initial_position{};
  bool friction = true;
  bool gravity = true;
  double encoder_noise_counts = 0.0;
  int cards = 1;
  int initial_error = 0;
  int a_initial_error = 0;
  int p_initial_error = 0;
  double a_initial_delay = 0.0;
  bool a_initial_keeps_outputs = false;
  int da_bits = 12;
  double origin_width = 0.5;
  double limit_margin = 0.5;
  double alarm_current_limit_time = 0.0;
  std::string write_log;
  std::string outputs_file;
  bool ad_loopback = true;
  std::vector<FaultInjection> faults;
};

/// Parses a config file (strict).
VirtualCardConfig load_virtual_card_config(const std::string& path);
/// The config named by ARMBENCH_VPCI8136_CONFIG, or the defaults with the model files resolved.
VirtualCardConfig virtual_card_config_from_environment();

}  // namespace armbench::hw
