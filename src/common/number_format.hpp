#pragma once
// Checked fixed-point formatting of doubles for the CSV writers (metrics.csv, time series).
//
// Input : a double. Output: "%.6f" text (std::to_chars, locale-free, so identical runs give
// identical bytes); NaN and infinities as "nan", "inf", "-inf". The buffer holds the longest
// finite double in fixed notation (309 integer digits + sign + point + 6 decimals), and a failed
// conversion throws instead of appending whatever the buffer held.
#include <charconv>
#include <stdexcept>
#include <string>
#include <system_error>

namespace armbench {

inline constexpr std::size_t kFixed6BufferSize = 330;

/// Appends `v` with 6 decimals to `out`.
inline void append_fixed6(std::string& out, double v) {
  char buf[kFixed6BufferSize];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  if (r.ec != std::errc()) throw std::range_error("cannot format the number " + std::to_string(v));
  out.append(buf, r.ptr);
}

inline std::string fixed6(double v) {
  std::string s;
  append_fixed6(s, v);
  return s;
}

}  // namespace armbench
