#pragma once
// What the virtual PCI-8136 sees of the robot: the servo amplifiers' command inputs, the motor
// encoders and the switch positions. The card logic (virtual_card.hpp) talks only to this, so it is
// tested with a test double; the production implementation is the Bullet plant (plant_robot.hpp).
//
// Inputs : set_voltage(6 volts at the amplifier inputs), advance_steps(n physics steps).
// Outputs: x4 quadrature motor-encoder counts, true joint position (controller units, mm / deg,
//          for the limit and origin switches, which sit on the links), joint range ends.
#include <array>
#include <cstddef>
#include <cstdint>

namespace armbench::hw {

inline constexpr std::size_t kCardAxes = 6;

class SimulatedRobot {
 public:
  virtual ~SimulatedRobot() = default;
  /// Zero-order hold until the next call (volts, after the card's clamp and quantization).
  virtual void set_voltage(const std::array<double, kCardAxes>& volts) = 0;
  virtual void advance_steps(std::int64_t steps) = 0;
  virtual double physics_dt() const = 0;
  virtual double time() const = 0;  ///< simulated seconds since reset
  /// Raw x4 count of the motor encoder of joint j (zero at the D-H zero pose).
  virtual std::int64_t encoder_count(std::size_t j) const = 0;
  /// True link position of joint j in mm (J1) or degrees.
  virtual double joint_position(std::size_t j) const = 0;
  /// Range ends of joint j in mm / deg (where the end-limit switches sit).
  virtual double range_lower(std::size_t j) const = 0;
  virtual double range_upper(std::size_t j) const = 0;
  /// Longest time any amplifier has been continuously in current limit up to now, s (what the
  /// servo amplifier's overload alarm watches). 0 when the robot does not model it.
  virtual double current_limited_seconds() const { return 0.0; }
};

}  // namespace armbench::hw
