#include "experiment/results_format.hpp"

#include <charconv>

#include "common/robot_layout.hpp"

namespace armbench::experiment {

namespace {
constexpr std::string_view kLearnedPrefix = "learned_";
constexpr std::string_view kCsvExtension = ".csv";
}  // namespace

std::string learned_state_file_name(const std::string& controller) {
  return std::string(kLearnedPrefix) + controller + ".txt";
}

std::string final_learned_state_file_name(const std::string& controller) {
  return std::string(kLearnedPrefix) + controller + "_final.txt";
}

std::string timeseries_file_name(const std::string& controller, int cycle) {
  return std::string(kTimeseriesPrefix) + controller + "_c" + std::to_string(cycle) + std::string(kCsvExtension);
}

std::optional<int> timeseries_cycle(const std::string& name, const std::string& controller) {
  const std::string prefix = std::string(kTimeseriesPrefix) + controller + "_c";
  const std::size_t ext = kCsvExtension.size();
  if (name.size() <= prefix.size() + ext || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - ext, ext, kCsvExtension) != 0)
    return std::nullopt;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - ext);
  int cycle = 0;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), cycle);
  if (res.ec != std::errc() || res.ptr != digits.data() + digits.size()) return std::nullopt;
  return cycle;
}

std::string column_name(std::string_view label, std::string_view suffix) {
  std::string name(label);
  name += suffix;
  return name;
}

std::string timeseries_header(bool cartesian) {
  std::string h(kTimeColumn);
  for (std::size_t j = 0; j < kNumJoints; ++j)
    for (std::string_view s : kJointColumnSuffixes) h.append(",").append(column_name(kJointLabels[j], s));
  if (cartesian) {
    for (std::string_view a : kToolAxes)
      for (std::string_view s : kToolColumnSuffixes) h.append(",").append(column_name(a, s));
  }
  return h;
}

}  // namespace armbench::experiment
