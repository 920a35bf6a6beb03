#pragma once
// Plain-text serialisation helpers for learned state (rule tables, network parameters, mu).
//
// Format: whitespace-separated tokens; a section is `<tag> <count>` followed by count numbers
// written with 17 significant digits, which round-trips every double exactly.
// Input : a stream positioned at a section. Output: the values, or std::runtime_error naming
//         the expected tag / count and what was found, or the value outside its range. A failed
//         read leaves the stream just after the offending token (the caller reports its line).
#include <array>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

#include "control/networks/network_state.hpp"

namespace armbench::control {

void write_section(std::ostream& out, std::string_view tag, std::span<const double> values);
/// The range value `index` of a section must lie in: "" when `value` is acceptable, else the range
/// it must lie in (e.g. "[-1, 1] (sofc.consequent_limit)").
using ValueCheck = std::function<std::string(std::size_t index, double value)>;

/// Reads `<tag> <count> v...`; throws unless tag and count match exactly, all values parse as
/// finite numbers and `check` (when given) accepts each one as it is read.
void read_section(std::istream& in, std::string_view tag, std::span<double> values, const ValueCheck& check = {});
/// Writes / expects a single word (a header token such as the controller name).
void write_token(std::ostream& out, std::string_view token);
void expect_token(std::istream& in, std::string_view token);

/// A trained network's learned state, three sections: `<prefix>_sizes 3 inputs hidden outputs`,
/// `<prefix>_mu 1 mu`, `<prefix>_theta P theta...`.
void write_network_state(std::ostream& out, std::string_view prefix, const std::array<std::size_t, 3>& sizes, double mu,
                         std::span<const double> theta);
/// Reads what write_network_state wrote into theta (size P) and returns mu; throws unless the
/// sizes equal `layout.sizes`, mu lies in [mu_min, mu_max], every |theta| <= kMaxNetworkParameter
/// and every width (theta[width_begin..]) >= min_width: the ranges training keeps.
double read_network_state(std::istream& in, const NetworkLayout& layout, std::span<double> theta);

}  // namespace armbench::control
