#pragma once
// Real-time setup of the calling thread: SCHED_FIFO at a priority and mlockall, each when
// permitted. When not (no CAP_SYS_NICE / RLIMIT_RTPRIO, no RLIMIT_MEMLOCK, as in a container or
// without the systemd unit's limits) the result says so and the caller warns and runs best effort.
//
// Inputs : priority (1..99), whether to lock memory.
// Outputs: RealtimeStatus (what was obtained, the errno text of what was not).
#include <string>

namespace armbench::hw {

struct RealtimeStatus {
  bool fifo = false;
  bool memory_locked = false;
  std::string fifo_error, lock_error;
};

RealtimeStatus enter_realtime(int priority, bool lock_memory);

/// CLOCK_MONOTONIC in nanoseconds (the clock of clock_nanosleep and of std::chrono::steady_clock).
long long monotonic_ns() noexcept;
/// Sleeps until the absolute CLOCK_MONOTONIC time `deadline_ns` (TIMER_ABSTIME; resumes after EINTR).
void sleep_until_ns(long long deadline_ns) noexcept;

}  // namespace armbench::hw
