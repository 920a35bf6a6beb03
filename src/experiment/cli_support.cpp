#include "experiment/cli_support.hpp"

#include <ostream>
#include <sstream>

namespace armbench::experiment {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string join_command_line(int argc, const char* const* argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  return s;
}

std::vector<std::filesystem::path> case_input_paths(const CaseConfig& cfg,
                                                    const std::optional<std::filesystem::path>& state_dir) {
  std::vector<std::filesystem::path> inputs = {cfg.file, cfg.urdf, cfg.actuators};
  if (state_dir) inputs.push_back(*state_dir);
  return inputs;
}

int check_and_print_thresholds(const Thresholds& t, const std::string& case_name, const std::vector<MetricsRow>& rows,
                               std::ostream& out) {
  const std::vector<ThresholdCheck> checks = check_thresholds(t, case_name, rows);
  out << format_threshold_table(checks);
  int failed = 0;
  for (const ThresholdCheck& c : checks)
    if (!c.pass()) ++failed;
  out << case_name << ": " << (checks.size() - static_cast<std::size_t>(failed)) << "/" << checks.size()
      << " bounds met\n";
  return failed;
}

}  // namespace armbench::experiment
