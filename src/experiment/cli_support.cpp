#include "experiment/cli_support.hpp"

#include "common/config_error.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>

namespace armbench::experiment {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

namespace {

// `name`, the next name of the list `s`, is refused when empty or already among `names`.
void check_list_name(const std::string& s, const std::vector<std::string>& names, const std::string& name) {
  if (name.empty()) throw UsageError("--controllers '" + s + "': an empty controller name");
  if (std::find(names.begin(), names.end(), name) != names.end())
    throw UsageError("--controllers '" + s + "': '" + name + "' is named twice");
}

}  // namespace

std::vector<std::string> parse_controller_list(const std::string& s) {
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = s.find(',', begin);
    const std::string name = s.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    check_list_name(s, names, name);
    names.push_back(name);
    if (comma == std::string::npos) return names;
    begin = comma + 1;
  }
}

std::string join_command_line(const std::vector<std::string>& argv) {
  // POSIX shell quoting: an argument with anything but [A-Za-z0-9_@%+=:,./-] goes in '...'.
  static constexpr std::string_view kPlain = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_@%+=:,./-";
  std::string s;
  for (const std::string& a : argv) {
    if (!s.empty()) s += ' ';
    if (!a.empty() && a.find_first_not_of(kPlain) == std::string::npos) {
      s += a;
      continue;
    }
    s += '\'';
    for (char c : a) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
    s += '\'';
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
                               const std::vector<std::string>& controllers_run, std::ostream& out) {
  std::vector<ThresholdCheck> checks;
  std::size_t skipped = 0;
  for (const ThresholdCheck& c : check_thresholds(t, case_name, rows)) {
    if (std::find(controllers_run.begin(), controllers_run.end(), c.entry.controller) == controllers_run.end())
      ++skipped;
    else
      checks.push_back(c);
  }
  if (checks.empty())
    throw ConfigError(t.file, 0, "cases", case_name,
                      "no bounds for this case and its controllers: the gate would check nothing");
  out << format_threshold_table(checks);
  int failed = 0;
  for (const ThresholdCheck& c : checks)
    if (!c.pass()) ++failed;
  out << case_name << ": " << (checks.size() - static_cast<std::size_t>(failed)) << "/" << checks.size()
      << " bounds met";
  if (skipped > 0) out << " (" << skipped << " bounds of controllers not run skipped)";
  out << "\n";
  return failed;
}

void check_thresholds_cover(const Thresholds& t, const std::string& case_name,
                            const std::vector<std::string>& controllers) {
  for (const ThresholdEntry& e : t.entries)
    if (e.case_name == case_name &&
        std::find(controllers.begin(), controllers.end(), e.controller) != controllers.end())
      return;
  throw ConfigError(t.file, 0, "cases", case_name,
                    "no bounds for this case and its controllers: the gate would check nothing");
}

void check_threshold_cases(const Thresholds& t, const std::vector<std::string>& known) {
  for (const ThresholdEntry& e : t.entries)
    if (std::find(known.begin(), known.end(), e.case_name) == known.end())
      throw ConfigError(t.file, 0, "cases", e.case_name, "not a case of this run");
}

}  // namespace armbench::experiment
