#pragma once
// What a channel of one cycle did: tracks, oscillates or is unstable, from its error and its
// control signal (the sweep table's `class` column; results/sweeps/README.md repeats this).
//
// Inputs (one channel, the K samples of a cycle of duration T = t_K - t_0):
//   r(k) reference, y(k) measured, e(k) = r(k) - y(k), u(k) command in V (none for X/Y/Z).
//   A = max r - min r, the reference's excursion; scale S = max(A, 1 mm or deg).
// Definitions, in this order:
//   unstable   a non-finite sample, or max |e| > S: the joint strayed further from its reference
//              than the whole planned motion spans (or 1 mm / 1 deg when it is held still).
//   oscillates the error or the command swings back and forth faster than kOscillationHz:
//              f_e = (crossings of e through the band +-h_e, h_e = max(0.02 S, 0.01)) / (2 T),
//              f_u = (reversals of u by more than h_u = max(0.1 (max u - min u), 0.1 V)) / (2 T);
//              oscillates when f_e > kOscillationHz or f_u > kOscillationHz. A smooth response to
//              the paper's references swings about once per second or less (a 4 s sine, a
//              2.5 s move, 2 s square sides); a limit cycle or a chattering command many times.
//   tracks     otherwise.
// Outputs: the class and the two rates (for tests and plots). No allocation beyond the result.
#include <span>
#include <string_view>
#include <vector>

#include "experiment/cycle_record.hpp"

namespace armbench::sweep {

inline constexpr double kOscillationHz = 2.0;

enum class Behaviour { Tracks, Oscillates, Unstable };
std::string_view behaviour_name(Behaviour b);

struct Classification {
  Behaviour behaviour = Behaviour::Tracks;
  double error_swing_hz = 0.0;    ///< f_e
  double command_swing_hz = 0.0;  ///< f_u (0 without a command)
  double error_to_scale = 0.0;    ///< max |e| / S
};

/// One channel; `command` empty for the tool-point channels.
Classification classify_channel(std::span<const double> reference, std::span<const double> measured,
                                std::span<const double> command, double duration_s, double unit_floor = 1.0);

/// Every channel of a cycle, in the order of experiment::compute_metrics (J1..J6, then X, Y, Z).
std::vector<Classification> classify_cycle(const experiment::CycleRecord& record);

}  // namespace armbench::sweep
