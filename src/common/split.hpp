#pragma once
// A text split at every occurrence of one separator character.
// Input: the text and the separator. Output: views into the text (valid while it lives), in order:
// n separators give n + 1 fields, so "a..b" gives {"a", "", "b"} and an empty text one empty field.
// Used for CSV lines (csv_fields.hpp, the time-series reader) and dotted parameter keys.
#include <string_view>
#include <vector>

namespace armbench {

inline std::vector<std::string_view> split_at(std::string_view text, char separator) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    fields.push_back(text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin));
    if (end == std::string_view::npos) return fields;
    begin = end + 1;
  }
}

}  // namespace armbench
