#include "telemetry/stream_hub.hpp"

#include <algorithm>

namespace armbench::telemetry {

std::vector<std::shared_ptr<StreamClient>> StreamHub::live_clients() const {
  std::vector<std::shared_ptr<StreamClient>> live;
  std::lock_guard<std::mutex> lock(mutex_);
  std::erase_if(clients_, [](const std::weak_ptr<StreamClient>& w) { return w.expired(); });
  live.reserve(clients_.size());
  for (const auto& w : clients_)
    if (auto c = w.lock()) live.push_back(std::move(c));
  return live;
}

bool StreamHub::add(const std::shared_ptr<StreamClient>& client) {
  if (live_clients().size() >= client_limit_) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  clients_.push_back(client);
  return true;
}

void StreamHub::publish(Channel channel, std::uint64_t timestamp_ns, std::string payload) {
  const std::vector<std::shared_ptr<StreamClient>> live = live_clients();
  if (live.empty()) return;
  const auto shared = std::make_shared<const std::string>(std::move(payload));  // one copy for every client
  for (const auto& c : live) c->deliver(channel, timestamp_ns, shared);
}

std::size_t StreamHub::clients() const { return live_clients().size(); }

}  // namespace armbench::telemetry
