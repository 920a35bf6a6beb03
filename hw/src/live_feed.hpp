#pragma once
// Where armbench-rt's real-time loop hands its samples to the telemetry thread (rt_telemetry.hpp):
// a preallocated single-producer single-consumer ring of LiveSample records.
//
// Inputs : set up before the loop: the ring (nullptr: no telemetry) and the head every sample
//          starts from (the controller's name, cycle 1, the samples of the run).
// Work   : push() is called by the loop once per cycle, after the card write: it copies the
//          head, fills the cycle's values and tries the ring (a full ring drops and counts).
//          Nothing in it allocates, locks, throws or makes a system call.
#include <cstddef>
#include <span>

#include "telemetry/live_sample.hpp"
#include "telemetry/spsc_ring.hpp"

namespace armbench::hw {

using SampleRing = telemetry::SpscRing<telemetry::LiveSample>;

struct LiveFeed {
  SampleRing* ring = nullptr;
  telemetry::LiveSample head;
  std::int64_t prev_execution_ns = -1;  ///< kept by the loop: the last finished cycle's
  bool prev_overrun = false;

  /// `fuzzy`, `network`: the command's parts (Controller::last_command_parts), n joints each.
  void push(std::size_t k, double t, const telemetry::Joints& ref, std::span<const double> measured,
            const telemetry::Joints& command, const telemetry::Joints& fuzzy,
            const telemetry::Joints& network) noexcept {
    if (ring == nullptr) return;
    telemetry::LiveSample s = head;
    s.k = static_cast<std::uint32_t>(k);
    s.t = t;
    s.reference = ref;
    for (std::size_t i = 0; i < measured.size() && i < s.position.size(); ++i) s.position[i] = measured[i];
    s.total = command;
    s.fuzzy = fuzzy;
    s.network = network;
    s.prev_execution_ns = prev_execution_ns;
    s.prev_overrun = prev_overrun;
    ring->try_push(s);
  }
};

}  // namespace armbench::hw
