#pragma once
// One control sample as the live channels show it: the record a producer (the simulator's monitor,
// armbench-rt's real-time loop) hands to the telemetry side. Trivially copyable and of fixed size,
// so the real-time loop can copy it into a preallocated ring (spsc_ring.hpp) without allocating.
//
// Units  : controller units (mm for J1, degrees for J2..J6), volts, seconds; tool point in mm,
//          robot base frame.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "common/robot_layout.hpp"

namespace armbench::telemetry {

using Joints = std::array<double, kNumJoints>;
using Point = std::array<double, 3>;

struct LiveSample {
  std::array<char, 16> controller{};   ///< NUL-terminated name (flc, sofc, sfrbfnc, pid, hfnc)
  std::int32_t cycle = 1;              ///< 1-based learning cycle
  std::uint32_t k = 0;                 ///< sample index in the cycle
  std::uint32_t samples = 1;           ///< samples in a cycle
  double t = 0.0;                      ///< s since the start of the cycle
  Joints reference{}, position{};      ///< theta_r(k), theta_y(k)
  Joints fuzzy{}, network{}, total{};  ///< the parts of u(k) and u(k), V
  bool has_tool = false;               ///< tool points below are set
  Point tool_reference{}, tool_measured{};
  // armbench-rt: the sample is pushed inside its cycle, before that cycle's time is known.
  std::int64_t prev_execution_ns = -1;  ///< the previous cycle's execution time, -1 when none
  bool prev_overrun = false;            ///< the previous cycle finished after its next deadline

  void set_controller(std::string_view name) noexcept {
    controller.fill('\0');
    name.copy(controller.data(), std::min(name.size(), controller.size() - 1));
  }
  std::string_view controller_name() const noexcept { return {controller.data()}; }
};

static_assert(std::is_trivially_copyable_v<LiveSample>, "copied into the real-time ring");

}  // namespace armbench::telemetry
