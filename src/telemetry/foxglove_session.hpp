#pragma once
// One WebSocket client of a telemetry server (armbench serve, armbench-rt --telemetry), speaking the Foxglove WebSocket
// protocol v1 as a server (foxglove_channels.hpp) over Boost.Beast.
//
// Inputs : the upgraded TCP socket and its HTTP upgrade request (the HTTP session checked the
//          token and that the client offers the subprotocol), the hub it registers with.
// Protocol: on accept it sends serverInfo and advertise; it reads subscribe / unsubscribe (text,
//          JSON); anything else (malformed JSON, an unknown op or field, a bad id, a binary
//          message, more than kMaxMessageBytes) is answered with a status message of level 2
//          (error) and the connection stays up. Data goes out as binary Message Data frames of
//          the subscribed channels only.
// Threads: deliver() is called from the run's threads; it queues under a mutex (bounded by the
//          hub's queue_limit, beyond it a live sample is dropped and counted) and posts one flush to
//          the socket's executor, where every read and write happens.
#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "telemetry/stream_hub.hpp"

namespace armbench::telemetry {

inline constexpr std::size_t kMaxMessageBytes = std::size_t{64} * 1024;

/// What serverInfo tells a client about the server.
struct ServerIdentity {
  std::string name;  ///< "armbench serve", "armbench-rt"
  std::string session_id;
  double max_stream_rate_hz = 200.0;
};

class FoxgloveSession final : public StreamClient, public std::enable_shared_from_this<FoxgloveSession> {
 public:
  FoxgloveSession(boost::asio::ip::tcp::socket&& socket, StreamHub& hub, ServerIdentity identity);
  /// Completes the handshake for `request` and starts reading.
  void start(const boost::beast::http::request<boost::beast::http::string_body>& request);
  void deliver(Channel channel, std::uint64_t timestamp_ns, const std::shared_ptr<const std::string>& payload) override;

 private:
  struct Frame {
    bool binary = false;
    std::uint32_t subscription = 0;
    std::uint64_t timestamp_ns = 0;
    std::shared_ptr<const std::string> payload;
  };
  void on_accept(boost::beast::error_code ec);
  void read();
  void on_read(boost::beast::error_code ec);
  void handle_text(const std::string& text);
  void subscribe(const nlohmann::json& msg);
  void unsubscribe(const nlohmann::json& msg);
  void send_text(const nlohmann::json& msg);  ///< never dropped (control messages are few)
  void enqueue(Frame frame, bool droppable);
  void flush();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  StreamHub& hub_;
  ServerIdentity identity_;
  boost::beast::flat_buffer buffer_;
  std::mutex mutex_;  // guards everything below
  std::deque<Frame> queue_;
  std::map<std::uint32_t, std::uint32_t> subscription_of_channel_;
  bool open_ = false, scheduled_ = false;
  Frame current_;  // the frame being written (owned until the write completes)
  std::array<std::uint8_t, 13> header_{};
};

}  // namespace armbench::telemetry
