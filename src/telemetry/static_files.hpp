#pragma once
// Which file a URL path names under a served root, refusing everything outside it.
//
// Inputs : the root directory and the URL path below its mount point ("/index.html",
//          "/case2-0001/metrics.csv"), still percent-encoded, without the query.
// Output : the regular file to serve, or nullopt: a malformed percent escape, a NUL, a
//          backslash, any "." or ".." segment, a hidden segment (".x"), a path that is not a
//          regular file, or one whose canonical path (symbolic links resolved) leaves the
//          canonical root. "/" and a directory name serve its index.html.
// mime_type(): the Content-Type for a file name (text/html, application/javascript, ...).
#include <filesystem>
#include <optional>
#include <string_view>

namespace armbench::telemetry {

std::optional<std::filesystem::path> resolve_static(const std::filesystem::path& root, std::string_view url_path);
std::string_view mime_type(const std::filesystem::path& file);

}  // namespace armbench::telemetry
