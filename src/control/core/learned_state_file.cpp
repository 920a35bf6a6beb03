#include "control/core/learned_state_file.hpp"

#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "control/core/text_sections.hpp"

namespace armbench::control {
namespace {

/// The values of one rule table, read and written as one contiguous section.
constexpr std::size_t kTableValues = std::size_t{kNumLabels} * kNumLabels;
static_assert(sizeof(RuleTable) == sizeof(double) * kTableValues, "RuleTable must be contiguous");

constexpr std::string_view kHeader = "armbench-control-learned-state-v1";

std::string table_tag(std::size_t joint) { return "rule_table_J" + std::to_string(joint + 1); }

}  // namespace

void write_learned_state(std::ostream& out, const LearnedFileLayout& layout, const LearnedState& state) {
  write_token(out, kHeader);
  write_token(out, layout.controller);
  const double sizes[2] = {static_cast<double>(layout.joints), static_cast<double>(layout.fuzzy_joints)};
  write_section(out, "joints", sizes);
  if (layout.rule_tables)
    for (std::size_t i = 0; i < layout.fuzzy_joints; ++i)
      write_section(out, table_tag(i), std::span<const double>(&state.rule_tables[i][0][0], kTableValues));
  if (layout.network)
    write_network_state(
        out, layout.network->tag, layout.network->sizes, state.network.mu,
        std::span<const double>(state.network.theta.data(), static_cast<std::size_t>(state.network.theta.size())));
  write_token(out, "end");
  if (!out) throw std::runtime_error("learned state: write failed");
}

LearnedState read_learned_state(std::istream& in, const LearnedFileLayout& layout, const LearnedState& current) {
  LearnedState s = current;  // everything is parsed into a copy, so a malformed file changes nothing
  expect_token(in, kHeader);
  expect_token(in, layout.controller);
  double sizes[2];
  read_section(in, "joints", sizes);
  if (sizes[0] != static_cast<double>(layout.joints) || sizes[1] != static_cast<double>(layout.fuzzy_joints))
    throw std::runtime_error("learned state: joints " + std::to_string(sizes[0]) + "/" + std::to_string(sizes[1]) +
                             " differ from this controller's " + std::to_string(layout.joints) + "/" +
                             std::to_string(layout.fuzzy_joints));
  std::ostringstream limit;
  limit << "+-" << layout.rule_limit << " (the consequent bound: sofc.consequent_limit, or flc.universe_limit)";
  const ValueCheck within_limit = [&](std::size_t, double v) {
    return std::abs(v) <= layout.rule_limit ? std::string() : limit.str();
  };
  if (layout.rule_tables)
    for (std::size_t i = 0; i < layout.fuzzy_joints; ++i)
      read_section(in, table_tag(i), std::span<double>(&s.rule_tables[i][0][0], kTableValues), within_limit);
  if (layout.network)
    s.network.mu =
        read_network_state(in, *layout.network,
                           std::span<double>(s.network.theta.data(), static_cast<std::size_t>(s.network.theta.size())));
  expect_token(in, "end");
  if (std::string trailing; in >> trailing)
    throw std::runtime_error("learned state: '" + trailing.substr(0, 40) + "' after 'end' (nothing may follow it)");
  return s;
}

}  // namespace armbench::control
