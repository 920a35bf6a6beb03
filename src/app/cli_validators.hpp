#pragma once
// CLI11 validators shared by the subcommands: numbers that must be finite and of sane magnitude
// (so `fk nan` or `--q6 1e400` is a usage error, exit 1, and the message prints a short bound,
// never a 309-digit number), and integers given as plain digits (so `--seed 1e29` is refused
// instead of saturating).
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace armbench::app {

/// Finite and |v| <= 1e6 (mm, deg: far beyond any joint or workspace value).
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data() + (text.starts_with('+') ? 1 : 0), end, v);
        const bool overflow = r.ec == std::errc::result_out_of_range && r.ptr == end;  // 1e400
        if (!overflow && (text.empty() || r.ec != std::errc() || r.ptr != end))
          return "'" + text.substr(0, 40) + "' is not a finite number within +-1e6";
        if (overflow) return "'" + text.substr(0, 40) + "' is not a finite number within +-1e6";
        if (!std::isfinite(v) || std::abs(v) > 1e6)
          return "'" + text.substr(0, 40) + "' is not a finite number within +-1e6";
        return "";
      },
      "FINITE", "finite_number");
}

/// Plain decimal digits, at most `max` (e.g. a seed, a cycle count).
inline CLI::Validator plain_integer(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (text.empty() || r.ec != std::errc() || r.ptr != end || v < min || v > max)
          return "'" + text.substr(0, 40) + "' is not an integer in " + std::to_string(min) + ".." +
                 std::to_string(max);
        return "";
      },
      "INT in " + std::to_string(min) + ".." + std::to_string(max), "plain_integer");
}

}  // namespace armbench::app
