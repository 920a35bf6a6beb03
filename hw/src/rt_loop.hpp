#pragma once
// The periodic loop of armbench-rt: at every absolute deadline (clock_nanosleep, TIMER_ABSTIME)
// read -> supervise -> controller update -> write, then record timing and the cycle's samples.
// On a trip (or a stop signal, or a card error) every D/A goes to 0 V in the same cycle and the
// loop returns; at the end of the reference it also writes 0 V.
//
// Inputs : the open hardware, a controller (reset by the caller), the reference table at the
//          control rate (controller units, J1..J6), the supervisor, the stop flag (the number of
//          the stop signal that arrived, set by its handler: signals.hpp), the period, the live
//          feed (live_feed.hpp: each cycle's sample to the telemetry ring, or nowhere).
// Outputs: LoopResult (trip, cycles run, card error code); the TimingRecorder and CycleRecord
//          (both pre-allocated by the caller for the whole reference: nothing is allocated inside).
#include <atomic>
#include <csignal>
#include <cstdint>
#include <vector>

#include "control/controller.hpp"
#include "experiment/cycle_record.hpp"
#include "live_feed.hpp"
#include "pci8136_hardware.hpp"
#include "supervisor.hpp"
#include "timing_stats.hpp"

namespace armbench::hw {

struct LoopResult {
  Trip trip;
  std::size_t cycles = 0;
  I16 card_error = ERR_NoError;
  long long zero_written_ns = 0;  ///< CLOCK_MONOTONIC time the final 0 V writes completed
};

LoopResult run_loop(Pci8136Hardware& hardware, control::Controller& controller,
                    const std::vector<experiment::JointSample>& reference, Supervisor& supervisor,
                    TimingRecorder& timing, experiment::CycleRecord& record, const volatile std::sig_atomic_t& stop,
                    double period_s, LiveFeed& feed);

}  // namespace armbench::hw
