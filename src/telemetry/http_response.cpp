#include "telemetry/http_response.hpp"

#include <fstream>
#include <sstream>

#include "telemetry/static_files.hpp"

namespace armbench::telemetry {

namespace http = boost::beast::http;
using nlohmann::json;

json error_body(const std::string& message, const std::string& field) { return {{"error", message}, {"field", field}}; }

Response json_response(const Request& req, http::status status, const json& body) {
  Response res{status, req.version()};
  res.set(http::field::content_type, "application/json");
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(req.keep_alive());
  res.body() = body.dump();
  res.prepare_payload();
  return res;
}

Response file_response(const Request& req, const std::filesystem::path& root, std::string_view url_path) {
  const std::optional<std::filesystem::path> f = resolve_static(root, url_path);
  if (!f) return json_response(req, http::status::not_found, error_body("not found"));
  std::ifstream in(*f, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  Response res{http::status::ok, req.version()};
  res.set(http::field::content_type, std::string(mime_type(*f)));
  res.set("X-Content-Type-Options", "nosniff");
  res.keep_alive(req.keep_alive());
  if (req.method() != http::verb::head) res.body() = content.str();
  res.prepare_payload();
  return res;
}

}  // namespace armbench::telemetry
