#pragma once
// Small helpers shared by `armbench run` and `armbench reproduce`: splitting --controllers,
// rebuilding the command line for the manifest, threshold checks with a printed table, and the
// optional renderings (a rendering failure is reported and never loses the numbers).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "experiment/metrics.hpp"
#include "experiment/thresholds.hpp"

namespace armbench::experiment {

std::vector<std::string> split_list(const std::string& comma_separated);
/// argv as one line a POSIX shell reads back to the same argv (arguments quoted where needed).
std::string join_command_line(const std::vector<std::string>& argv);

/// Checks `rows` of `case_name` against the thresholds file; prints the table to `out`.
/// Returns the number of failed bounds.
int check_and_print_thresholds(const Thresholds& t, const std::string& case_name, const std::vector<MetricsRow>& rows,
                               std::ostream& out);

}  // namespace armbench::experiment
