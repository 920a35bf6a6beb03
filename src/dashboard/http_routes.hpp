#pragma once
// What armbench serve answers over HTTP (everything but the WebSocket upgrade, http_session.hpp).
//
// Routes (every answer of /api is JSON; an error is {"error": message, "field": field}):
//   GET  /api/cases               the case files offered
//   GET  /api/case?name=case2     one case: its text, controllers and the form's parameters
//   GET  /api/status              the run status (also streamed on /armbench/run_status)
//   GET  /api/runs                this session's runs with their output links
//   POST /api/run                 start a run (run_request.hpp); 400 naming the field, 409 busy
//   POST /api/pause | /api/resume | /api/stop     409 when nothing runs
//   POST /api/speed {"speed": N}
//   GET  /runs/<id>/<file>        the run output root (CSV, PNG, manifest), read-only
//   GET  /<file>                  the static directory (the bundled page)
// Bodies of POST must be JSON objects (or empty for pause/resume/stop) without unknown fields;
// malformed JSON is 400. Anything else: 404 / 405.
#include "dashboard/run_manager.hpp"
#include "dashboard/run_request.hpp"
#include "telemetry/http_response.hpp"

namespace armbench::dashboard {

using telemetry::Request;
using telemetry::Response;

class HttpRoutes {
 public:
  HttpRoutes(ServeDirs dirs, RunManager& runs) : dirs_(std::move(dirs)), runs_(runs) {}
  Response handle(const Request& req) const;

 private:
  Response api(const Request& req, std::string_view path, std::string_view query) const;
  Response post(const Request& req, std::string_view path) const;

  ServeDirs dirs_;
  RunManager& runs_;
};

}  // namespace armbench::dashboard
