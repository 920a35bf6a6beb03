#include "control/core/text_sections.hpp"

#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace armbench::control {
namespace {
// "[lo, hi] (why)" with the numbers as a stream prints them (1e-06, 1e+06).
std::string range_text(double lo, double hi, std::string_view why) {
  std::ostringstream s;
  s << '[' << lo << ", " << hi << "] (" << why << ')';
  return s.str();
}
}  // namespace

void write_section(std::ostream& out, std::string_view tag, std::span<const double> values) {
  const auto old_precision = out.precision(std::numeric_limits<double>::max_digits10);
  out << tag << ' ' << values.size() << '\n';
  for (std::size_t i = 0; i < values.size(); ++i) out << values[i] << ((i + 1) % 8 == 0 ? '\n' : ' ');
  out << '\n';
  out.precision(old_precision);
}

void read_section(std::istream& in, std::string_view tag, std::span<double> values, const ValueCheck& check) {
  expect_token(in, tag);
  std::size_t count = 0;
  if (!(in >> count)) throw std::runtime_error("learned state: section '" + std::string(tag) + "': missing count");
  if (count != values.size())
    throw std::runtime_error("learned state: section '" + std::string(tag) + "' has " + std::to_string(count) +
                             " values, expected " + std::to_string(values.size()));
  for (std::size_t i = 0; i < count; ++i) {
    std::string word;
    if (!(in >> word))
      throw std::runtime_error("learned state: section '" + std::string(tag) + "': truncated at value " +
                               std::to_string(i));
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !std::isfinite(v))
      throw std::runtime_error("learned state: section '" + std::string(tag) + "': value " + std::to_string(i) +
                               " is not a finite number: '" + word.substr(0, 40) + "'");
    if (check) {
      if (const std::string range = check(i, v); !range.empty())
        throw std::runtime_error("learned state: section '" + std::string(tag) + "': value " + std::to_string(i) +
                                 " = " + word.substr(0, 40) + " is outside " + range);
    }
    values[i] = v;
  }
}

void write_token(std::ostream& out, std::string_view token) { out << token << '\n'; }

void expect_token(std::istream& in, std::string_view token) {
  std::string word;
  if (!(in >> word)) throw std::runtime_error("learned state: expected '" + std::string(token) + "', got end of input");
  if (word != token)
    throw std::runtime_error("learned state: expected '" + std::string(token) + "', got '" + word + "'");
}

void write_network_state(std::ostream& out, std::string_view prefix, const std::array<std::size_t, 3>& sizes, double mu,
                         std::span<const double> theta) {
  const std::string p(prefix);
  const double size_values[3] = {static_cast<double>(sizes[0]), static_cast<double>(sizes[1]),
                                 static_cast<double>(sizes[2])};
  write_section(out, p + "_sizes", size_values);
  const double mu_value[1] = {mu};
  write_section(out, p + "_mu", mu_value);
  write_section(out, p + "_theta", theta);
}

double read_network_state(std::istream& in, const NetworkLayout& layout, std::span<double> theta) {
  const std::string p(layout.tag);
  const std::array<std::size_t, 3>& sizes = layout.sizes;
  double found[3];
  read_section(in, p + "_sizes", found);
  if (found[0] != static_cast<double>(sizes[0]) || found[1] != static_cast<double>(sizes[1]) ||
      found[2] != static_cast<double>(sizes[2]))
    throw std::runtime_error("learned state: " + p + " sizes " + std::to_string(found[0]) + "-" +
                             std::to_string(found[1]) + "-" + std::to_string(found[2]) +
                             " differ from this network's " + std::to_string(sizes[0]) + "-" +
                             std::to_string(sizes[1]) + "-" + std::to_string(sizes[2]));
  double mu[1];
  const std::string mu_range = range_text(layout.mu_min, layout.mu_max, "the LM damping bounds");
  read_section(in, p + "_mu", mu, [&](std::size_t, double v) {
    return layout.mu_min <= v && v <= layout.mu_max ? std::string() : mu_range;
  });
  const std::string width_range = range_text(layout.min_width, kMaxNetworkParameter, "an RBF width, rbfn.min_width");
  const std::string theta_range = range_text(-kMaxNetworkParameter, kMaxNetworkParameter, "kMaxNetworkParameter");
  read_section(in, p + "_theta", theta, [&](std::size_t i, double v) {
    if (i >= layout.width_begin)
      return v >= layout.min_width && v <= kMaxNetworkParameter ? std::string() : width_range;
    return std::abs(v) <= kMaxNetworkParameter ? std::string() : theta_range;
  });
  return mu[0];
}

}  // namespace armbench::control
