#include "telemetry/foxglove_session.hpp"

#include <algorithm>
#include <array>

#include <boost/asio/post.hpp>

namespace armbench::telemetry {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using nlohmann::json;

namespace {

// Unknown fields are refused, not ignored: a misspelt field must not pass silently.
std::string unknown_field(const json& obj, std::initializer_list<const char*> allowed) {
  // item.key(), not a structured binding: clang 14 (the sanitize preset) cannot capture one in a lambda.
  for (const auto& item : obj.items()) {
    const std::string& key = item.key();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) return key;
  }
  return {};
}

bool is_u32(const json& v) { return v.is_number_unsigned() && v.get<std::uint64_t>() <= 0xffffffffULL; }

}  // namespace

FoxgloveSession::FoxgloveSession(net::ip::tcp::socket&& socket, StreamHub& hub, ServerIdentity identity)
    : ws_(std::move(socket)), hub_(hub), identity_(std::move(identity)) {}

void FoxgloveSession::start(const beast::http::request<beast::http::string_body>& request) {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(websocket::stream_base::decorator([name = identity_.name](websocket::response_type& res) {
    res.set(beast::http::field::sec_websocket_protocol, std::string(kSubprotocol));
    res.set(beast::http::field::server, name);
  }));
  ws_.read_message_max(kMaxMessageBytes);
  ws_.async_accept(request, beast::bind_front_handler(&FoxgloveSession::on_accept, shared_from_this()));
}

void FoxgloveSession::on_accept(beast::error_code ec) {
  if (ec) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
  }
  send_text(server_info(identity_.name, identity_.session_id, identity_.max_stream_rate_hz));
  send_text(advertise());
  if (!hub_.add(shared_from_this())) {
    send_text(status_message(2, "too many clients; closing"));
    ws_.async_close(websocket::close_code::try_again_later, [self = shared_from_this()](beast::error_code) {});
    return;
  }
  read();
}

void FoxgloveSession::read() {
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
}

void FoxgloveSession::on_read(beast::error_code ec) {
  if (ec == websocket::error::message_too_big) {
    send_text(status_message(2, "message larger than " + std::to_string(kMaxMessageBytes) + " bytes"));
    return;  // Beast fails the connection after this error; nothing more is read
  }
  if (ec) {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = false;
    return;
  }
  const bool text = ws_.got_text();
  std::string message = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  if (text)
    handle_text(message);
  else
    send_text(status_message(2, "binary client messages are not accepted (no clientPublish capability)"));
  read();
}

void FoxgloveSession::handle_text(const std::string& text) {
  const json msg = json::parse(text, nullptr, false);
  if (msg.is_discarded() || !msg.is_object()) return send_text(status_message(2, "malformed JSON: expected an object"));
  if (!msg.contains("op") || !msg["op"].is_string()) return send_text(status_message(2, "missing string field 'op'"));
  const std::string op = msg["op"];
  if (op == "subscribe") return subscribe(msg);
  if (op == "unsubscribe") return unsubscribe(msg);
  send_text(status_message(2, "unsupported op '" + op + "' (subscribe, unsubscribe)"));
}

void FoxgloveSession::subscribe(const json& msg) {
  if (const std::string f = unknown_field(msg, {"op", "subscriptions"}); !f.empty())
    return send_text(status_message(2, "subscribe: unknown field '" + f + "'"));
  if (!msg.contains("subscriptions") || !msg["subscriptions"].is_array())
    return send_text(status_message(2, "subscribe: 'subscriptions' must be an array"));
  for (const json& s : msg["subscriptions"]) {
    if (!s.is_object() || !unknown_field(s, {"id", "channelId"}).empty() || !s.contains("id") ||
        !s.contains("channelId") || !is_u32(s["id"]) || !is_u32(s["channelId"])) {
      send_text(status_message(2, "subscribe: each subscription is {id, channelId} with unsigned 32-bit integers"));
      continue;
    }
    const auto id = s["id"].get<std::uint32_t>();
    const auto channel = s["channelId"].get<std::uint32_t>();
    std::string problem;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool id_used = std::any_of(subscription_of_channel_.begin(), subscription_of_channel_.end(),
                                       [&](const auto& e) { return e.second == id; });
      if (!is_channel(channel))
        problem = "no channel " + std::to_string(channel);
      else if (id_used)
        problem = "subscription id " + std::to_string(id) + " is in use";
      else if (subscription_of_channel_.count(channel))
        problem = "channel " + std::to_string(channel) + " is subscribed already";
      else
        subscription_of_channel_[channel] = id;
    }
    if (!problem.empty()) send_text(status_message(2, "subscribe: " + problem));
  }
}

void FoxgloveSession::unsubscribe(const json& msg) {
  if (const std::string f = unknown_field(msg, {"op", "subscriptionIds"}); !f.empty())
    return send_text(status_message(2, "unsubscribe: unknown field '" + f + "'"));
  if (!msg.contains("subscriptionIds") || !msg["subscriptionIds"].is_array())
    return send_text(status_message(2, "unsubscribe: 'subscriptionIds' must be an array"));
  std::lock_guard<std::mutex> lock(mutex_);
  for (const json& id : msg["subscriptionIds"]) {
    if (!is_u32(id)) continue;
    std::erase_if(subscription_of_channel_, [&](const auto& e) { return e.second == id.get<std::uint32_t>(); });
  }
}

void FoxgloveSession::send_text(const json& msg) {
  Frame f;
  f.payload = std::make_shared<const std::string>(msg.dump());
  enqueue(std::move(f), false);
}

void FoxgloveSession::deliver(Channel channel, std::uint64_t timestamp_ns,
                              const std::shared_ptr<const std::string>& payload) {
  Frame f;
  f.binary = true;
  f.timestamp_ns = timestamp_ns;
  f.payload = payload;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = subscription_of_channel_.find(static_cast<std::uint32_t>(channel));
    if (it == subscription_of_channel_.end()) return;
    f.subscription = it->second;
  }
  // Only the live samples may be dropped: a run's status and its cycles' metrics are few and
  // must arrive (the page's buttons follow the status).
  enqueue(std::move(f), channel != Channel::run_status && channel != Channel::cycle_metrics);
}

void FoxgloveSession::enqueue(Frame frame, bool droppable) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!open_) return;
    if (droppable && queue_.size() >= hub_.queue_limit()) {
      hub_.count_drop();
      return;
    }
    queue_.push_back(std::move(frame));
    if (scheduled_) return;  // the write chain in progress will take it
    scheduled_ = true;
  }
  net::post(ws_.get_executor(), [self = shared_from_this()] { self->flush(); });
}

// Runs on the socket's executor: writes one frame, then itself again until the queue is empty.
void FoxgloveSession::flush() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty() || !open_) {
      scheduled_ = false;
      return;
    }
    current_ = std::move(queue_.front());
    queue_.pop_front();
  }
  auto done = [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) {
      std::lock_guard<std::mutex> lock(self->mutex_);
      self->open_ = false;
      self->scheduled_ = false;
      self->queue_.clear();
      return;
    }
    self->flush();
  };
  ws_.binary(current_.binary);
  if (!current_.binary) return ws_.async_write(net::buffer(*current_.payload), std::move(done));
  header_ = message_data_header(current_.subscription, current_.timestamp_ns);
  const std::array<net::const_buffer, 2> frame{net::buffer(header_), net::buffer(*current_.payload)};
  ws_.async_write(frame, std::move(done));
}

}  // namespace armbench::telemetry
