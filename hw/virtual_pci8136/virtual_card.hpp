#pragma once
// The virtual PCI-8136: the card's behaviour behind the vendor C API (pci8136.h), backed by a
// SimulatedRobot. pci8136_c_api.cpp forwards every _8136_* call to one instance of this class.
//
// Inputs : the _8136_* calls (same arguments, same I16 error codes), the wall clock
//          (std::chrono::steady_clock), the VirtualCardConfig (fault injections).
// Outputs: the card's registers as a program reads them; the D/A output registers (a file that
//          outlives the process with config.outputs_file); a log of every _8136_A_Write_Volt and
//          every fault activation (written to config.write_log at close / destruction, and
//          before an injected crash; the bare register writes are counted in the registers only).
//
// Behaviour modelled:
//   - time: before every I/O call the robot is advanced by the wall-clock time elapsed since
//     _8136_Initial (whole physics steps; the remainder carries over), so a loop that is late is
//     late for the robot too;
//   - D/A: clamp to +-10 V, quantization to da_bits (code = round(v / 10 V * 2^(bits-1)), limited
//     to the signed code range); the robot receives the quantized voltage; zero after A_Initial
//     (unless a_initial_keeps_outputs). The output registers (output_registers.hpp) outlive the
//     process when outputs_file is set: a later process, or a test, sees what a dead one left;
//   - _8136_A_Write_Value is the bare register write: lock-free, no allocation, no log entry, safe
//     from a signal handler (armbench-rt's crash handler calls it); the robot sees the new value
//     from the next I/O call on. _8136_A_Write_Volt syncs the robot first and logs the write;
//   - A/D: with ad_loopback (default) A/D input c reads D/A output c (a loop-back wiring, what
//     armbench-rt's read-back of the outputs uses), else 0 V;
//   - encoders: 32-bit counters wrapping modulo 2^32, from the motor encoders' x4 counts, divided
//     down for x1 / x2; zero at the D-H zero pose until _8136_P_Clear (as after homing);
//   - digital inputs (pci8136.h layout): origin switches within origin_width of the D-H zero,
//     end-limit switches within limit_margin of the range ends, alarm, plus injected faults;
//   - errors: no card, init error codes, calls before init, bad card / channel / encoder numbers,
//     null pointers, non-finite voltages, unsupported encoder formats;
//   - the crash fault (test only): the I/O call that finds it due writes the log, then raises the
//     signal inside the card call, as a crash in a driver would.
// Single-threaded use (the real library is not reentrant either); a mutex guards every call but
// the register write.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pci8136.h"
#include "virtual_pci8136/output_registers.hpp"
#include "virtual_pci8136/simulated_robot.hpp"
#include "virtual_pci8136/virtual_card_config.hpp"

namespace armbench::hw {

/// One line of the write log: t (card seconds since _8136_Initial), event ("write", "init",
/// "close", "fault:<kind>"), channel (-1 when not channel-specific), requested and applied volts.
struct CardLogEntry {
  double t = 0.0;
  std::string event;
  int channel = -1;
  double requested = 0.0;
  double applied = 0.0;
};

using RobotFactory = std::function<std::unique_ptr<SimulatedRobot>(const VirtualCardConfig&)>;

class VirtualCard {
 public:
  VirtualCard(VirtualCardConfig config, RobotFactory factory);
  ~VirtualCard();  ///< writes the log if the program never called _8136_S_Close
  VirtualCard(const VirtualCard&) = delete;
  VirtualCard& operator=(const VirtualCard&) = delete;

  I16 initial(I16* exist_cards);
  I16 close();
  I16 set_timer_value(I16 card, U16 value);
  I16 int_enable(I16 card, U16 type);
  I16 a_initial(I16 card);
  I16 a_write_volt(I16 card, I16 channel, F64 volt);
  I16 a_write_value(I16 card, I16 channel, I16 value) noexcept;  ///< async-signal-safe
  I16 a_read_volt(I16 card, I16 channel, F64* volt);
  I16 a_read_value(I16 card, I16 channel, I16* value);
  I16 p_initial(I16 card);
  I16 p_set_input_type(I16 card, I16 encoder, I16 format, I16 multiplier);
  I16 p_read(I16 card, I16 encoder, I32* count);
  I16 p_clear(I16 card, I16 encoder);
  I16 d_input(I16 card, I16 channel, I16* value);
  I16 d_input_a(I16 card, I32* value);

  /// Test access: applied D/A volts (the output register), the log so far, the card time.
  double applied_volts(int channel) const;
  std::vector<CardLogEntry> log() const;
  int writes() const;  ///< number of logged D/A writes (_8136_A_Write_Volt) since construction

  /// Code of the largest D/A value; volts per code = 10 / (max_code + 1).
  int max_code() const { return (1 << (config_.da_bits - 1)) - 1; }

 private:
  I16 check_card(I16 card) const noexcept;
  void sync();  ///< activates due faults, advances the robot to the wall clock
  void activate(const FaultInjection& fault, double t);
  double now() const;
  std::int32_t quantize_code(double volts) const;
  double volts_of(std::int32_t code) const { return code * PCI8136_DA_VOLT_MAX / (max_code() + 1); }
  I16 write_applied(I16 channel, double requested);
  void push_voltages();  ///< the output registers' voltages to the robot
  std::int32_t counter_value(int encoder) const;
  I32 input_bits() const;
  void flush_log();

  VirtualCardConfig config_;
  RobotFactory factory_;
  std::unique_ptr<SimulatedRobot> robot_;
  OutputRegisters registers_;
  mutable std::recursive_mutex mutex_;
  std::atomic<bool> open_ = false;  ///< atomic: read by the lock-free register write
  std::atomic<bool> analog_ready_ = false;
  bool encoder_ready_ = false;
  std::chrono::steady_clock::time_point start_;
  std::int64_t steps_done_ = 0;
  std::array<double, kCardAxes> requested_{};
  std::array<std::int64_t, kCardAxes> clear_base_{};
  std::array<std::int64_t, kCardAxes> jump_{};
  std::array<int, kCardAxes> divider_{};  ///< 4 / multiplier
  std::vector<bool> fault_active_;
  std::array<bool, kCardAxes> forced_pel_{}, forced_mel_{};
  bool forced_alarm_ = false;
  double delay_seconds_ = 0.0;
  double stall_seconds_ = 0.0;  ///< a one-shot stall, consumed by the next D_InputA
  std::vector<CardLogEntry> log_;
  int writes_ = 0;
};

/// The plant-backed robot (plant_robot.cpp); nullptr factory result never happens, errors throw.
std::unique_ptr<SimulatedRobot> make_plant_robot(const VirtualCardConfig& config);

}  // namespace armbench::hw
