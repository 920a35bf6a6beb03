#include "dashboard/http_routes.hpp"

namespace armbench::dashboard {

namespace http = boost::beast::http;
using nlohmann::json;
using telemetry::error_body;
using telemetry::json_response;

namespace {

std::string query_value(std::string_view query, std::string_view key) {
  std::size_t start = 0;
  while (start < query.size()) {
    const std::size_t end = std::min(query.find('&', start), query.size());
    const std::string_view pair = query.substr(start, end - start);
    if (pair.substr(0, key.size() + 1) == std::string(key) + "=") return std::string(pair.substr(key.size() + 1));
    start = end + 1;
  }
  return {};
}

// A POST body: empty (when allowed) or a JSON object; malformed JSON is a RequestError.
json body_of(const Request& req, bool empty_ok) {
  if (req.body().empty() && empty_ok) return json::object();
  json body = json::parse(req.body(), nullptr, false);
  if (body.is_discarded()) throw RequestError("", "malformed JSON in the request body");
  if (!body.is_object()) throw RequestError("", "the request body must be a JSON object");
  return body;
}

void no_fields(const json& body) {
  if (!body.empty()) throw RequestError(body.begin().key(), "unknown field '" + body.begin().key() + "'");
}

}  // namespace

Response HttpRoutes::handle(const Request& req) const {
  const std::string_view target(req.target().data(), req.target().size());
  const std::size_t q = target.find('?');
  const std::string_view path = target.substr(0, q);
  const std::string_view query = q == std::string_view::npos ? "" : target.substr(q + 1);
  try {
    if (path.substr(0, 5) == "/api/") return api(req, path, query);
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return json_response(req, http::status::method_not_allowed, error_body("only GET and HEAD serve files"));
    if (path.substr(0, 6) == "/runs/") return telemetry::file_response(req, dirs_.runs, path.substr(5));
    return telemetry::file_response(req, dirs_.static_files, path);
  } catch (const RequestError& e) {
    return json_response(req, http::status::bad_request, error_body(e.what(), e.field()));
  } catch (const Busy& e) {
    return json_response(req, http::status::conflict, error_body(e.what()));
  } catch (const std::exception& e) {
    return json_response(req, http::status::internal_server_error, error_body(e.what()));
  }
}

Response HttpRoutes::api(const Request& req, std::string_view path, std::string_view query) const {
  if (req.method() == http::verb::post) return post(req, path);
  if (req.method() != http::verb::get)
    return json_response(req, http::status::method_not_allowed, error_body("GET or POST"));
  if (path == "/api/cases") return json_response(req, http::status::ok, case_list(dirs_));
  if (path == "/api/case") {
    try {
      return json_response(req, http::status::ok, case_description(dirs_, query_value(query, "name")));
    } catch (const ConfigError& e) {
      throw RequestError("case", e.what());
    }
  }
  if (path == "/api/status") return json_response(req, http::status::ok, runs_.status());
  if (path == "/api/runs") return json_response(req, http::status::ok, runs_.history());
  return json_response(req, http::status::not_found, error_body("no such API endpoint"));
}

Response HttpRoutes::post(const Request& req, std::string_view path) const {
  const json nothing_runs = error_body("no run in progress");
  if (path == "/api/run") {
    if (runs_.busy()) throw Busy("a run is in progress; stop it first");  // before any file is written
    RunPlan plan = plan_run(body_of(req, false), dirs_, runs_.next_serial());
    const std::string id = plan.id;
    runs_.start(std::move(plan));
    return json_response(req, http::status::ok, {{"run_id", id}, {"output", "/runs/" + id + "/"}});
  }
  const json body = body_of(req, true);
  bool ok = false;
  if (path == "/api/pause" || path == "/api/resume") {
    no_fields(body);
    ok = runs_.pause(path == "/api/pause");
  } else if (path == "/api/stop") {
    no_fields(body);
    ok = runs_.stop();
  } else if (path == "/api/speed") {
    if (!body.contains("speed") || !body["speed"].is_number() || body.size() != 1 ||
        !(body["speed"].get<double>() > 0.0 && body["speed"].get<double>() <= kMaxSpeed))
      throw RequestError("speed", "expected {\"speed\": N} with N in (0, 1000]");
    ok = runs_.set_speed(body["speed"].get<double>());
  } else {
    return json_response(req, http::status::not_found, error_body("no such API endpoint"));
  }
  if (!ok) return json_response(req, http::status::conflict, nothing_runs);
  runs_.publish_status();
  return json_response(req, http::status::ok, runs_.status());
}

}  // namespace armbench::dashboard
