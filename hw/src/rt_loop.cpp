#include "rt_loop.hpp"

#include <cmath>

#include "realtime.hpp"

namespace armbench::hw {

namespace {

Trip card_trip(long cycle, I16 rc) noexcept { return Trip{TripReason::CardIo, cycle, -1, double(rc), 0}; }

// Bookkeeping after the cycle's write (the vectors were reserved: push_back does not allocate).
void record_cycle(experiment::CycleRecord& record, std::size_t n, std::size_t k, double period_s,
                  const experiment::JointSample& ref, const JointReadings& in, const experiment::JointSample& command,
                  const experiment::JointSample& fuzzy, const experiment::JointSample& network) {
  experiment::JointSample measured{};
  for (std::size_t i = 0; i < n; ++i) measured[i] = in.position[i];
  record.t.push_back(static_cast<double>(k) * period_s);
  record.reference.push_back(ref);
  record.measured.push_back(measured);
  record.command.push_back(command);
  record.fuzzy.push_back(fuzzy);
  record.network.push_back(network);
}

// A cycle that ended after the next deadline: the deadlines it ran past are skipped rather than
// caught up, and each counts as missed for the watchdog. After a stall (this VM stalls for up to
// ~100 ms) catching up ran the missed cycles back to back: reads microseconds apart that fed the
// controller and the encoder-jump check a burst of samples (the virtual card's plant moves in
// whole 0.5 ms physics steps: one such pair of reads showed 6 counts of J1 in 14 us, a false
// encoder-jump trip). Moves `deadline` to the first one at least half a period after `end` (so
// the next read is never microseconds after this one); returns how many were skipped.
int skip_missed_deadlines(long long end, long long& deadline, long long period_ns) noexcept {
  const long long missed = (end + period_ns / 2 - deadline) / period_ns + 1;
  deadline += missed * period_ns;
  return static_cast<int>(missed);
}

// The first reading seeds the encoder-jump check; the first deadline is one period away.
// The encoder-jump bound uses the longest time two samples can be apart: from the START of the
// previous read to the END of this one (a preemption inside a read must not look like a jump).
// Returns when this first read started; a card error becomes the result's trip.
long long read_first_sample(Pci8136Hardware& hw, Supervisor& supervisor, JointReadings& in, LoopResult& result) {
  const long long read_start = monotonic_ns();
  if ((result.card_error = hw.read(in)) != ERR_NoError) {
    result.trip = card_trip(0, result.card_error);
  } else {
    supervisor.start(in);
  }
  return read_start;
}

}  // namespace

LoopResult run_loop(Pci8136Hardware& hw, control::Controller& controller,
                    const std::vector<experiment::JointSample>& reference, Supervisor& supervisor,
                    TimingRecorder& timing, experiment::CycleRecord& record, const volatile std::sig_atomic_t& stop,
                    double period_s, LiveFeed& feed) {
  const auto period_ns = static_cast<long long>(std::llround(period_s * 1e9));
  const std::size_t n = controller.num_joints();
  LoopResult result;
  JointReadings in;
  experiment::JointSample command{}, fuzzy{}, network{};
  int consecutive_overruns = 0;

  long long previous_read_start = read_first_sample(hw, supervisor, in, result);
  long long deadline = monotonic_ns() + period_ns;

  for (std::size_t k = 0; k < reference.size() && !result.trip.active(); ++k) {
    sleep_until_ns(deadline);
    const long long wake = monotonic_ns();
    const I16 rc = hw.read(in);
    const long long read_end = monotonic_ns();
    if (rc != ERR_NoError) {
      result.card_error = rc;
      result.trip = card_trip(static_cast<long>(k), rc);
      break;
    }
    const double dt = (read_end - previous_read_start) * 1e-9;
    previous_read_start = wake;
    const experiment::JointSample& ref = reference[k];
    result.trip =
        supervisor.check(static_cast<long>(k), in, ref, dt, consecutive_overruns, controller.fault().active(), stop);
    if (result.trip.active()) {
      // The tripping cycle's timing is kept too (a late wake-up is often the story of a trip).
      timing.record(wake, monotonic_ns(), deadline + period_ns);
      break;
    }
    controller.update(static_cast<std::int64_t>(k), std::span<const double>(ref.data(), n),
                      std::span<const double>(in.position.data(), n), std::span<double>(command.data(), n));
    if (const I16 wrc = hw.write(std::span<const double>(command.data(), n))) {
      result.card_error = wrc;
      result.trip = card_trip(static_cast<long>(k), wrc);
      break;
    }
    controller.last_command_parts(std::span<double>(fuzzy.data(), n), std::span<double>(network.data(), n));
    // Inside the measured execution time: what telemetry costs the loop is in timing.csv.
    feed.push(k, static_cast<double>(k) * period_s, ref, std::span<const double>(in.position.data(), n), command, fuzzy,
              network);
    const long long end = monotonic_ns();
    deadline += period_ns;
    const bool overrun = timing.record(wake, end, deadline);
    consecutive_overruns = overrun ? consecutive_overruns + skip_missed_deadlines(end, deadline, period_ns) : 0;
    feed.prev_execution_ns = end - wake;
    feed.prev_overrun = overrun;
    record_cycle(record, n, k, period_s, ref, in, command, fuzzy, network);
    result.cycles = k + 1;
  }
  // A trip is acted on in the cycle it is found: 0 V on every channel now, before anything else.
  const I16 zrc = hw.write_zero();
  result.zero_written_ns = monotonic_ns();
  if (result.card_error == ERR_NoError) result.card_error = zrc;
  return result;
}

}  // namespace armbench::hw
