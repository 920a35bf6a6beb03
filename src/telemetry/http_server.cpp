#include "telemetry/http_server.hpp"

#include <chrono>
#include <optional>

#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "telemetry/foxglove_session.hpp"

namespace armbench::telemetry {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

// Compares without an early exit, so the time taken does not tell how much of a guess was right.
bool same_secret(std::string_view a, std::string_view b) {
  unsigned diff = static_cast<unsigned>(a.size() ^ b.size());
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned>(a[i] ^ b[i % (b.empty() ? 1 : b.size())]);
  return diff == 0 && !b.empty();
}

bool authorized(const Request& req, const std::string& token) {
  if (token.empty()) return true;
  const auto auth = req[http::field::authorization];
  if (auth.starts_with("Bearer ") && same_secret(std::string_view(auth.data() + 7, auth.size() - 7), token))
    return true;
  const std::string_view target(req.target().data(), req.target().size());
  const std::size_t q = target.find('?');
  if (q == std::string_view::npos) return false;
  std::string_view query = target.substr(q + 1);
  while (!query.empty()) {
    const std::size_t amp = std::min(query.find('&'), query.size());
    const std::string_view pair = query.substr(0, amp);
    if (pair.starts_with("token=") && same_secret(pair.substr(6), token)) return true;
    query.remove_prefix(std::min(amp + 1, query.size()));
  }
  return false;
}

bool offers_subprotocol(const Request& req) {
  const auto offered = req[http::field::sec_websocket_protocol];
  std::string_view list(offered.data(), offered.size());
  while (!list.empty()) {
    const std::size_t comma = std::min(list.find(','), list.size());
    std::string_view item = list.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item == kSubprotocol) return true;
    list.remove_prefix(std::min(comma + 1, list.size()));
  }
  return false;
}

Response plain_error(unsigned version, http::status status, const std::string& message) {
  Response res{status, version};
  res.set(http::field::content_type, "application/json");
  if (status == http::status::unauthorized) res.set(http::field::www_authenticate, "Bearer");
  res.body() = nlohmann::json{{"error", message}, {"field", ""}}.dump();
  res.keep_alive(false);
  res.prepare_payload();
  return res;
}

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, std::shared_ptr<ServerContext> context)
      : stream_(std::move(socket)), context_(std::move(context)) {}
  void run() { read(); }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(kMaxHeaderBytes);
    parser_->body_limit(kMaxBodyBytes);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::eof) return close();
    if (ec == http::error::body_limit) return send(plain_error(11, http::status::payload_too_large, "body too large"));
    if (ec == http::error::header_limit)
      return send(plain_error(11, http::status::request_header_fields_too_large, "header too large"));
    if (ec) return send(plain_error(11, http::status::bad_request, "malformed HTTP request: " + ec.message()));
    Request req = parser_->release();
    if (!authorized(req, context_->token))
      return send(plain_error(req.version(), http::status::unauthorized, "a token is required (Bearer or ?token=)"));
    if (beast::websocket::is_upgrade(req)) return upgrade(req);
    send(context_->handler(req));
  }

  void upgrade(const Request& req) {  // async_accept reads req at once (Beast keeps no reference)
    if (!offers_subprotocol(req))
      return send(plain_error(req.version(), http::status::bad_request,
                              "WebSocket clients must offer the subprotocol foxglove.websocket.v1"));
    stream_.expires_never();
    std::make_shared<FoxgloveSession>(stream_.release_socket(), context_->hub, context_->identity)->start(req);
  }

  void send(Response res) {
    response_ = std::make_shared<Response>(std::move(res));
    http::async_write(stream_, *response_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec || !self->response_->keep_alive()) return self->close();
      self->read();
    });
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  beast::tcp_stream stream_;
  std::shared_ptr<ServerContext> context_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<Response> response_;
};

}  // namespace

HttpServer::HttpServer(net::io_context& ioc, const tcp::endpoint& endpoint, ServerContext context)
    : ioc_(ioc), acceptor_(net::make_strand(ioc)), context_(std::make_shared<ServerContext>(std::move(context))) {
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(net::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections);
  accept();
}

unsigned short HttpServer::port() const { return acceptor_.local_endpoint().port(); }

void HttpServer::close() {
  beast::error_code ec;
  acceptor_.close(ec);
}

void HttpServer::accept() {
  acceptor_.async_accept(net::make_strand(ioc_), [this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), context_)->run();
    accept();
  });
}

}  // namespace armbench::telemetry
