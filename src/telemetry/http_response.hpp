#pragma once
// The HTTP answers every telemetry server shares: the request and response types, a JSON
// answer, and a file from a served root (static_files.hpp decides which file, if any).
//
// Inputs : the request (its version and keep-alive are echoed), a status and a JSON body; or a
//          root directory and the URL path below it.
// Outputs: the response; an error body is {"error": message, "field": field}. A file answer is
//          404 for anything resolve_static() refuses, else the file with its Content-Type and
//          "X-Content-Type-Options: nosniff" (no body for HEAD).
#include <filesystem>
#include <string>
#include <string_view>

#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

namespace armbench::telemetry {

using Request = boost::beast::http::request<boost::beast::http::string_body>;
using Response = boost::beast::http::response<boost::beast::http::string_body>;

nlohmann::json error_body(const std::string& message, const std::string& field = "");
/// A response of `status` with a JSON body, never cached.
Response json_response(const Request& req, boost::beast::http::status status, const nlohmann::json& body);
/// GET / HEAD of a file under `root` (url_path still percent-encoded, without the query).
Response file_response(const Request& req, const std::filesystem::path& root, std::string_view url_path);

}  // namespace armbench::telemetry
