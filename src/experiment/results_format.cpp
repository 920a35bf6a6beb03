#include "experiment/results_format.hpp"

#include <charconv>

#include "common/robot_layout.hpp"
#include "common/units.hpp"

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

namespace {
std::string quantity_name(std::string_view channel, std::string_view quantity, std::string_view unit) {
  std::string s;
  s.reserve(channel.size() + quantity.size() + unit.size() + 2);
  s.append(channel).append("_").append(quantity).append("_").append(unit);
  return s;
}
}  // namespace

std::string joint_column(std::size_t joint, std::string_view quantity) {
  const bool voltage = quantity.front() == 'u';  // u, u_fuzzy, u_net: the command and its parts
  return quantity_name(kJointLabels[joint], quantity,
                       voltage ? std::string_view("V") : units::controller_unit_name(kJointKinds[joint]));
}

std::string tool_column(std::string_view axis, std::string_view quantity) {
  return quantity_name(axis, quantity, "mm");
}

std::string timeseries_header(bool cartesian) {
  std::string h(kTimeColumn);
  auto add = [&h](const std::string& name) {
    h.push_back(',');
    h.append(name);
  };
  for (std::size_t j = 0; j < kNumJoints; ++j)
    for (std::string_view q : kJointQuantities) add(joint_column(j, q));
  if (cartesian) {
    for (std::string_view a : kToolAxes)
      for (std::string_view q : kToolQuantities) add(tool_column(a, q));
  }
  return h;
}

}  // namespace armbench::experiment
