#pragma once
// The listening side of armbench serve on Boost.Beast: accepts TCP connections, reads HTTP
// requests (bounded: kMaxHeaderBytes of header, kMaxBodyBytes of body, 30 s to send one),
// checks the token, and either answers through HttpRoutes or upgrades the connection to a
// Foxglove WebSocket session.
//
// Inputs : the endpoint, the token ("" when not required: loopback only, cmd_serve.cpp), the
//          routes and the stream hub.
// Token  : when set, every request carries it as "Authorization: Bearer <token>" or as the query
//          parameter token=<token> (browsers cannot set headers on a WebSocket); otherwise 401.
// Upgrade: only with the subprotocol foxglove.websocket.v1 offered (else 400).
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "dashboard/http_routes.hpp"
#include "dashboard/stream_hub.hpp"

namespace armbench::dashboard {

inline constexpr std::size_t kMaxHeaderBytes = 8 * 1024;
inline constexpr std::size_t kMaxBodyBytes = 64 * 1024;

struct ServerContext {
  const HttpRoutes& routes;
  StreamHub& hub;
  std::string token;
  std::string session_id;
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

}  // namespace armbench::dashboard
