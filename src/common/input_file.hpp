#pragma once
// Reading a user's input file whole, safely: only a regular file (a directory, a device such as
// /dev/zero or a FIFO is refused before it is opened, so nothing reads forever or blocks), at most
// `max_bytes` long. Errors are ConfigErrors naming the file. Header-only (armbench_common).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "common/config_error.hpp"

namespace armbench {

inline std::string read_input_file(const std::string& path, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) throw ConfigError(path, 0, "", "", "no such file");
  if (!fs::is_regular_file(st))
    throw ConfigError(path, 0, "", "", "not a regular file (a directory, device or FIFO is never read)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > max_bytes) throw ConfigError(path, 0, "", "", "larger than " + std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "", "", "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > max_bytes)  // it grew while being read
    throw ConfigError(path, 0, "", "", "larger than " + std::to_string(max_bytes) + " bytes");
  return text.str();
}

}  // namespace armbench
