#pragma once
// armbench-rt --telemetry: the live stream of the hardware loop, on the channels of armbench serve
// (Foxglove WebSocket protocol, src/telemetry), so that Foxglove / Lichtblick or a script monitor
// the real robot while it moves.
//
// Threads: the real-time loop pushes one LiveSample per cycle into ring() (telemetry/spsc_ring.hpp,
//          preallocated here: no allocation, lock or system call in the loop; when full the sample
//          is dropped and counted, the loop never waits). Two normal-priority threads, created
//          here, before the loop's thread enters SCHED_FIFO, with every asynchronous signal
//          blocked (the stop signals reach the main thread, signals.hpp): the drain thread pops the
//          ring every kDrainPeriod (20 ms) and publishes (sample_publisher.hpp); the server thread runs the
//          HTTP/WebSocket server. A slow or closed client loses messages (bounded queues), never
//          blocks either thread.
// HTTP   : GET /api/status: the run status (also on /armbench/run_status, about twice a second).
//          POST /api/run: the next run, only with --telemetry-hold (next_run.hpp: between runs,
//          every output at 0 V, checked before it is accepted); while a run goes it is refused
//          (409) with the reason, "parameters change only between runs, with every output at 0 V";
//          without --telemetry-hold, between runs too (this process runs one case). Anything
//          else: 404 / 405. Same rules as serve: bound to 127.0.0.1 unless --telemetry-bind with
//          --token (exposure.hpp), bounded requests, 401 without the token.
// Status : idle -> running -> finished | stopped | tripped | failed; execution_max_us and overruns
//          of the cycles received, ring_dropped (full ring), dropped (slow clients).
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/metrics.hpp"
#include "next_run.hpp"
#include "sample_publisher.hpp"
#include "telemetry/http_response.hpp"
#include "telemetry/live_sample.hpp"
#include "telemetry/spsc_ring.hpp"

namespace armbench::hw {

struct TelemetryOptions {
  std::string bind = "127.0.0.1";
  unsigned short port = 8765;        ///< 0: any free port (printed)
  std::string token;                 ///< required for a bind other than loopback
  std::size_t ring_capacity = 8192;  ///< samples (41 s at 200 Hz with no reader)
  std::size_t queue_limit = 2048;    ///< messages waiting per client
  std::size_t client_limit = 16;     ///< WebSocket clients at once
};

using SampleRing = telemetry::SpscRing<telemetry::LiveSample>;

class RtTelemetry {
 public:
  /// The drain thread wakes 50 times a second (4 samples a wake-up at 200 Hz): fewer wake-ups
  /// of the threads beside the loop's than one per cycle.
  static constexpr auto kDrainPeriod = std::chrono::milliseconds(20);
  static constexpr auto kFlushGrace = std::chrono::milliseconds(300);  ///< at the end, for queued messages

  /// Binds and starts both threads; throws std::invalid_argument naming the address when it cannot
  /// (armbench-rt: exit 2).
  explicit RtTelemetry(const TelemetryOptions& options);
  ~RtTelemetry();  ///< drains what is left, gives the clients kFlushGrace, stops both threads
  RtTelemetry(const RtTelemetry&) = delete;
  RtTelemetry& operator=(const RtTelemetry&) = delete;

  unsigned short port() const noexcept { return port_; }
  /// --telemetry-hold: POST /api/run offers the next run to `gate` (nullptr: refused).
  void set_gate(NextRunGate* gate) noexcept { gate_ = gate; }
  SampleRing& ring() noexcept { return ring_; }

  /// Before the loop: the run about to start (not real-time).
  void run_starting(TelemetryRun run);
  /// After the loop, every output at 0 V: the final state, its message and the run's metrics rows.
  void run_ended(const std::string& state, const std::string& message, const std::vector<experiment::MetricsRow>& rows);
  nlohmann::json status() const;

 private:
  struct Server;
  telemetry::Response offer_run(const telemetry::Request& req);
  void drain_loop();
  void drain_once();
  void publish_status();
  nlohmann::json status_locked() const;

  SampleRing ring_;
  std::unique_ptr<Server> server_;
  unsigned short port_ = 0;
  mutable std::mutex mutex_;  // guards the ring's consumer side, the publisher and the status below
  SamplePublisher publisher_;
  TelemetryRun run_;
  std::string state_ = "idle", message_;
  std::uint64_t ring_dropped_at_start_ = 0;
  std::atomic<bool> running_{false}, quit_{false};
  std::atomic<NextRunGate*> gate_{nullptr};
  std::thread drain_thread_;
};

}  // namespace armbench::hw
