#pragma once
// Plain-text serialisation helpers for learned state (rule tables, network parameters, mu).
//
// Format: whitespace-separated tokens; a section is `<tag> <count>` followed by count numbers
// written with 17 significant digits, which round-trips every double exactly.
// Input : a stream positioned at a section. Output: the values, or std::runtime_error naming
//         the expected tag / count and what was found.
#include <cstddef>
#include <iosfwd>
#include <span>
#include <string_view>

namespace armbench::control {

void write_section(std::ostream& out, std::string_view tag, std::span<const double> values);
/// Reads `<tag> <count> v...`; throws unless tag and count match exactly and all values parse
/// as finite numbers.
void read_section(std::istream& in, std::string_view tag, std::span<double> values);
/// Writes / expects a single word (a header token such as the controller name).
void write_token(std::ostream& out, std::string_view token);
void expect_token(std::istream& in, std::string_view token);

}  // namespace armbench::control
