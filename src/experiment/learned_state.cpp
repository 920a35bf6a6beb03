#include "experiment/learned_state.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "common/config_error.hpp"
#include "common/input_file.hpp"
#include "experiment/staging_dir.hpp"

namespace armbench::experiment {

void save_learned_state_file(const control::Controller& c, const std::filesystem::path& file) {
  std::ostringstream out;
  c.save_learned_state(out);
  write_file_atomically(file, out.str());
}

void load_learned_state_file(control::Controller& c, const std::filesystem::path& file, const std::string& case_file,
                             int line, const std::string& field) {
  std::error_code ec;  // a path the system refuses (a name over NAME_MAX, no permission) is a ConfigError too
  if (!std::filesystem::exists(file, ec))
    throw ConfigError(case_file, line, field, file.string(),
                      "learned-state file not found" + (ec ? " (" + ec.message() + ")" : std::string()));
  // A regular file of at most kMaxLearnedStateBytes (a device or FIFO is refused, never read).
  std::istringstream in(read_input_file(file.string(), kMaxLearnedStateBytes));
  try {
    c.load_learned_state(in);
  } catch (const std::runtime_error& e) {
    // The reader stops just after the offending token: its line in the learned-state file.
    in.clear();
    const auto stop = static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0));
    const std::string& text = in.str();
    const int file_line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min(stop, text.size()), '\n'));
    std::string problem = e.what();
    if (problem.starts_with("learned state: ")) problem.erase(0, 15);
    throw ConfigError(file.string(), file_line, "", "",
                      "malformed learned state: " + problem + " (loaded for " + case_file + ":" + std::to_string(line) +
                          " field '" + field + "')");
  }
}

std::optional<std::filesystem::path> initial_state_dir(const CaseConfig& cfg, const std::filesystem::path& out,
                                                       const std::optional<std::filesystem::path>& override_dir,
                                                       bool fresh) {
  if (override_dir) return override_dir;
  if (fresh) return std::nullopt;
  return resolve_initial_state_dir(cfg, out);
}

std::filesystem::path initial_state_file(const CaseConfig& cfg, const std::filesystem::path& dir,
                                         const std::string& controller) {
  std::filesystem::path file = learned_state_file(dir, controller);
  // Only a missing file is reported here; one that is not a regular file is refused by the loader.
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw ConfigError(cfg.file.string(), cfg.initial_state_line, "initial_state_from", file.string(),
                      ec ? "the learned-state file cannot be checked (" + ec.message() + ")"
                         : "no learned state for this controller (run the case it comes from first)");
  return file;
}

void load_initial_state(control::Controller& c, const CaseConfig& cfg, const std::filesystem::path& file) {
  load_learned_state_file(c, file, cfg.file.string(), cfg.initial_state_line, "initial_state_from");
}

}  // namespace armbench::experiment
