#pragma once
// The listening side of a telemetry server (armbench serve, armbench-rt --telemetry) on
// Boost.Beast: accepts TCP connections, reads HTTP requests (bounded: kMaxHeaderBytes of header,
// kMaxBodyBytes of body, 30 s to send one), checks the token, and either answers through the
// program's handler or upgrades the connection to a Foxglove WebSocket session.
//
// Inputs : the endpoint, the token ("" when not required: loopback only, check_exposure()), the
//          handler of every non-upgrade request (called on the server's thread; it must not
//          throw: http_response.hpp), the stream hub and the identity serverInfo gives.
// Token  : when set, every request carries it as "Authorization: Bearer <token>" or as the query
//          parameter token=<token> (browsers cannot set headers on a WebSocket); otherwise 401.
// Upgrade: only with the subprotocol foxglove.websocket.v1 offered (else 400).
#include <functional>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "telemetry/foxglove_session.hpp"
#include "telemetry/http_response.hpp"
#include "telemetry/stream_hub.hpp"

namespace armbench::telemetry {

inline constexpr std::size_t kMaxHeaderBytes = std::size_t{8} * 1024;
inline constexpr std::size_t kMaxBodyBytes = std::size_t{64} * 1024;

struct ServerContext {
  std::function<Response(const Request&)> handler;
  StreamHub& hub;
  std::string token;
  ServerIdentity identity;
};

class HttpServer {
 public:
  /// Binds and listens; throws boost::system::system_error when the endpoint is taken.
  HttpServer(boost::asio::io_context& ioc, const boost::asio::ip::tcp::endpoint& endpoint, ServerContext context);
  unsigned short port() const;
  void close();

 private:
  void accept();
  boost::asio::io_context& ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::shared_ptr<ServerContext> context_;
};

}  // namespace armbench::telemetry
