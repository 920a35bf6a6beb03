#include "experiment/learned_state.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/config_error.hpp"
#include "experiment/staging_dir.hpp"

namespace armbench::experiment {

void save_learned_state_file(const control::Controller& c, const std::filesystem::path& file) {
  std::ostringstream out;
  c.save_learned_state(out);
  write_file_atomically(file, out.str());
}

void load_learned_state_file(control::Controller& c, const std::filesystem::path& file, const std::string& case_file,
                             int line, const std::string& field) {
  std::ifstream in(file);
  if (!in) throw ConfigError(case_file, line, field, file.string(), "learned-state file not found");
  try {
    c.load_learned_state(in);
  } catch (const std::runtime_error& e) {
    throw ConfigError(case_file, line, field, file.string(), std::string("malformed learned state: ") + e.what());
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
  const std::filesystem::path file = learned_state_file(dir, controller);
  if (!std::filesystem::is_regular_file(file))
    throw ConfigError(cfg.file.string(), cfg.initial_state_line, "initial_state_from", file.string(),
                      "no learned state for this controller (run the case it comes from first)");
  return file;
}

void load_initial_state(control::Controller& c, const CaseConfig& cfg, const std::filesystem::path& file) {
  load_learned_state_file(c, file, cfg.file.string(), cfg.initial_state_line, "initial_state_from");
}

}  // namespace armbench::experiment
