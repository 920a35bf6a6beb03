#pragma once
// The fan-out from the simulation to the WebSocket clients: publish() never blocks on a client.
//
// Inputs : payloads (JSON text) with their channel and timestamp, from any thread (the run's job
//          threads); clients (FoxgloveSession) registering themselves.
// Outputs: each live client's deliver(), which queues the message only when the client
//          subscribed to that channel and its queue is not full (then the message is dropped and
//          counted: a slow or stalled browser loses samples, the simulation never waits).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "telemetry/foxglove_channels.hpp"

namespace armbench::telemetry {

class StreamClient {
 public:
  virtual ~StreamClient() = default;
  virtual void deliver(Channel channel, std::uint64_t timestamp_ns,
                       const std::shared_ptr<const std::string>& payload) = 0;
};

class StreamHub {
 public:
  /// `queue_limit`: messages a client may have waiting; `client_limit`: clients at once.
  StreamHub(std::size_t queue_limit, std::size_t client_limit)
      : queue_limit_(queue_limit), client_limit_(client_limit) {}

  /// False when client_limit clients are connected already.
  bool add(const std::shared_ptr<StreamClient>& client);
  void publish(Channel channel, std::uint64_t timestamp_ns, std::string payload);

  std::size_t clients() const;
  std::size_t queue_limit() const noexcept { return queue_limit_; }
  void count_drop() noexcept { dropped_.fetch_add(1, std::memory_order_relaxed); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::vector<std::shared_ptr<StreamClient>> live_clients() const;  ///< prunes the closed ones

  std::size_t queue_limit_, client_limit_;
  mutable std::mutex mutex_;
  mutable std::vector<std::weak_ptr<StreamClient>> clients_;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace armbench::telemetry
