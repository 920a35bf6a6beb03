#pragma once
// Learned-state files (learned_<controller>.txt): the controller's own plain-text format
// (Controller::save_learned_state), written atomically; loading a missing file is a ConfigError
// naming the case file's field that pointed at it, a malformed one a ConfigError naming the file,
// its line and that field. Where a run finds its learned state
// is decided here once, for the simulator runner (`armbench run`) and armbench-rt alike.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "control/controller.hpp"
#include "experiment/case_config.hpp"

namespace armbench::experiment {

/// The directory a run loads learned state from: `override_dir` when given, else (unless `fresh`)
/// the case's initial_state_from resolved next to the output directory `out`; nullopt: start from
/// the controller's initial state.
std::optional<std::filesystem::path> initial_state_dir(const CaseConfig& cfg, const std::filesystem::path& out,
                                                       const std::optional<std::filesystem::path>& override_dir,
                                                       bool fresh);
/// learned_<controller>.txt in `dir`; a ConfigError on the case's initial_state_from when it is absent.
std::filesystem::path initial_state_file(const CaseConfig& cfg, const std::filesystem::path& dir,
                                         const std::string& controller);
/// Loads `file` (from initial_state_file) into `c`; errors name the case's initial_state_from.
void load_initial_state(control::Controller& c, const CaseConfig& cfg, const std::filesystem::path& file);

/// The largest learned-state file read: the SFRBFNC's of Cases 1-3 is about 8 kB.
inline constexpr std::uintmax_t kMaxLearnedStateBytes = 1u << 20;

void save_learned_state_file(const control::Controller& c, const std::filesystem::path& file);
/// `case_file`/`line`/`field` name where the file was asked for (for the error message). A
/// missing file is a ConfigError on that field; a malformed one (control/core/learned_state_file.hpp:
/// also values outside their ranges, anything after `end`), one that is not a regular file or
/// larger than kMaxLearnedStateBytes, a ConfigError naming the learned-state file and its line.
void load_learned_state_file(control::Controller& c, const std::filesystem::path& file, const std::string& case_file,
                             int line, const std::string& field);

}  // namespace armbench::experiment
