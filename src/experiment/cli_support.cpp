#include "experiment/cli_support.hpp"

#include <ostream>
#include <sstream>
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

std::string join_command_line(const std::vector<std::string>& argv) {
  // POSIX shell quoting: an argument with anything but [A-Za-z0-9_@%+=:,./-] goes in '...'.
  static constexpr std::string_view kPlain =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_@%+=:,./-";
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
