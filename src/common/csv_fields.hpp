#pragma once
// One line of the project's CSV files split at its commas.
// Input: a line without its newline. Output: its fields, in order; a trailing comma ends in an empty
// last field, an empty line has no fields. No quoting: the project writes none (results_format.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "common/split.hpp"

namespace armbench {

inline std::vector<std::string> split_csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  if (line.empty()) return fields;
  for (std::string_view field : split_at(line, ',')) fields.emplace_back(field);
  return fields;
}

}  // namespace armbench
