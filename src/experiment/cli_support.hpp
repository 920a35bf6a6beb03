#pragma once
// Small helpers shared by `armbench run` and `armbench reproduce`: splitting --controllers,
// rebuilding the command line for the manifest, threshold checks with a printed table, and the
// optional renderings (a rendering failure is reported and never loses the numbers).
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "experiment/case_config.hpp"
#include "experiment/metrics.hpp"
#include "experiment/thresholds.hpp"

namespace armbench::experiment {

std::vector<std::string> split_list(const std::string& comma_separated);
std::string join_command_line(int argc, const char* const* argv);

/// Every file a run of `cfg` reads: the case file, the URDF, the actuator file and, when given,
/// the learned-state directory (for the --out policy: none of them may lie inside --out).
std::vector<std::filesystem::path> case_input_paths(const CaseConfig& cfg,
                                                    const std::optional<std::filesystem::path>& state_dir);

/// Checks `rows` of `case_name` against the thresholds file; prints the table to `out`.
/// Returns the number of failed bounds.
int check_and_print_thresholds(const Thresholds& t, const std::string& case_name, const std::vector<MetricsRow>& rows,
                               std::ostream& out);

}  // namespace armbench::experiment
