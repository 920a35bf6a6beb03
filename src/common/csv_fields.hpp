#pragma once
// One line of the project's CSV files split at its commas.
// Input: a line without its newline. Output: its fields, in order; a trailing comma ends in an empty
// last field, an empty line has no fields. No quoting: the project writes none (results_format.hpp).
#include <sstream>
#include <string>
#include <vector>

namespace armbench {

inline std::vector<std::string> split_csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace armbench
