#include "dashboard/serve.hpp"

#include <csignal>
#include <iostream>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include "dashboard/http_routes.hpp"
#include "telemetry/http_server.hpp"

namespace armbench::dashboard {

namespace net = boost::asio;

int serve(const ServeOptions& options) {
  net::io_context ioc{1};
  telemetry::StreamHub hub(options.queue_limit, options.client_limit);
  RunManager runs(hub, options.before_publish);
  const HttpRoutes routes(options.dirs, runs);
  const auto address = net::ip::make_address(options.bind);
  const std::string session_id = std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
  telemetry::HttpServer server(
      ioc, {address, options.port},
      telemetry::ServerContext{[&routes](const telemetry::Request& req) { return routes.handle(req); },
                               hub,
                               options.token,
                               {"armbench serve", session_id, 200.0}});
  net::signal_set signals(ioc, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) {
    server.close();
    ioc.stop();
  });
  const std::string host = address.is_v6() ? "[" + options.bind + "]" : options.bind;
  std::cout << "armbench serve: listening on http://" << host << ":" << server.port() << "/" << std::endl;
  ioc.run();
  return 0;  // ~RunManager stops a run in progress and waits until its outputs are written
}

}  // namespace armbench::dashboard
