#include "telemetry/static_files.hpp"

#include <algorithm>
#include <string>
#include <system_error>

namespace armbench::telemetry {

namespace fs = std::filesystem;

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<std::string> percent_decode(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return std::nullopt;
    const int hi = hex_value(s[i + 1]), lo = hex_value(s[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

bool safe_segments(const std::string& path) {
  if (path.find('\0') != std::string::npos || path.find('\\') != std::string::npos) return false;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view seg(path.data() + start, end - start);
    if (!seg.empty() && seg.front() == '.') return false;  // ".", "..", hidden files
    start = end + 1;
  }
  return true;
}

bool inside(const fs::path& file, const fs::path& root) {
  const auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  return r == root.end();
}

}  // namespace

std::optional<fs::path> resolve_static(const fs::path& root, std::string_view url_path) {
  if (url_path.empty() || url_path.front() != '/') return std::nullopt;
  const std::optional<std::string> decoded = percent_decode(url_path);
  if (!decoded || !safe_segments(*decoded)) return std::nullopt;
  std::error_code ec;
  const fs::path canonical_root = fs::canonical(root, ec);
  if (ec) return std::nullopt;
  fs::path p = canonical_root / fs::path(decoded->substr(1));
  if (fs::is_directory(p, ec)) p /= "index.html";
  const fs::path canonical = fs::canonical(p, ec);
  if (ec || !inside(canonical, canonical_root) || !fs::is_regular_file(canonical, ec)) return std::nullopt;
  return canonical;
}

std::string_view mime_type(const fs::path& file) {
  static constexpr std::pair<std::string_view, std::string_view> kTypes[] = {{".html", "text/html; charset=utf-8"},
                                                                             {".js", "application/javascript"},
                                                                             {".mjs", "application/javascript"},
                                                                             {".css", "text/css"},
                                                                             {".json", "application/json"},
                                                                             {".csv", "text/plain; charset=utf-8"},
                                                                             {".txt", "text/plain; charset=utf-8"},
                                                                             {".yaml", "text/plain; charset=utf-8"},
                                                                             {".md", "text/plain; charset=utf-8"},
                                                                             {".png", "image/png"},
                                                                             {".svg", "image/svg+xml"},
                                                                             {".urdf", "application/xml"},
                                                                             {".xml", "application/xml"},
                                                                             {".mp4", "video/mp4"}};
  const std::string ext = file.extension().string();
  for (const auto& [e, type] : kTypes)
    if (ext == e) return type;
  return "application/octet-stream";
}

}  // namespace armbench::telemetry
