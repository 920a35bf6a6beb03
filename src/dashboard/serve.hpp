#pragma once
// armbench serve as a whole: the HTTP/WebSocket server, the stream hub and the run manager on one
// io_context, until SIGINT or SIGTERM.
//
// Inputs : ServeOptions (cmd_serve.cpp checks them: the bind address, the token rule).
// Output : "armbench serve: listening on http://ADDRESS:PORT/" on stdout once it accepts
//          connections (PORT is the chosen one when 0 was asked). On SIGINT/SIGTERM a run in
//          progress is stopped, its completed cycles written like `armbench run`, and serve()
//          returns 0.
#include <string>

#include "dashboard/run_manager.hpp"
#include "dashboard/run_request.hpp"

namespace armbench::dashboard {

struct ServeOptions {
  std::string bind = "127.0.0.1";
  unsigned short port = 8080;
  std::string token;
  ServeDirs dirs;
  std::size_t queue_limit = 2048;  ///< messages waiting per client before new ones are dropped
  std::size_t client_limit = 64;   ///< WebSocket clients at once
  RunManager::BeforePublish before_publish;
};

int serve(const ServeOptions& options);

}  // namespace armbench::dashboard
