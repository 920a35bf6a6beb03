#pragma once
// The learned-state file of a controller: LearnedState (controller_state.hpp) as plain text.
//
// Format (whitespace-separated, numbers with 17 significant digits so a round trip is exact):
//   armbench-control-learned-state-v1
//   <controller name>
//   joints 2  N P
//   rule_table_J<i> 49 ...            one per fuzzy joint, when the preset learns its tables;
//                                     row = error label NB..PB, column = error-change label
//   <tag>_sizes 3 / <tag>_mu 1 / <tag>_theta P ...   when the compensator has a network
//                                     (tag "rbfn" for the SFRBFNC, "coupling" for the HFNC)
//   end                               nothing but white space may follow
// Inputs : a LearnedFileLayout (which sections this controller has, the ranges their values keep)
//          and a LearnedState / stream.
// Outputs: the text, or (read) a complete new LearnedState; read throws std::runtime_error
//          naming the section on malformed text and changes nothing. Malformed: a wrong header,
//          controller, size or count, a value that is not a finite number or outside the range
//          training keeps it in (a consequent beyond +-rule_limit, mu outside [mu_min, mu_max],
//          |theta| > kMaxNetworkParameter, an RBF width < min_width), anything after `end`.
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string_view>

#include "control/core/controller_state.hpp"

namespace armbench::control {

struct LearnedFileLayout {
  std::string_view controller;   ///< the name written and expected in the header
  std::size_t joints = 0;        ///< N
  std::size_t fuzzy_joints = 0;  ///< P
  bool rule_tables = false;      ///< the rule tables are learned (SOFC)
  double rule_limit = 0.0;       ///< |consequent| bound of learned tables (SofcLearning::consequent_limit)
  std::optional<NetworkLayout> network;
};

void write_learned_state(std::ostream& out, const LearnedFileLayout& layout, const LearnedState& state);
/// `current` supplies the sizes and the sections the file does not hold (the fixed FLC tables).
LearnedState read_learned_state(std::istream& in, const LearnedFileLayout& layout, const LearnedState& current);

}  // namespace armbench::control
