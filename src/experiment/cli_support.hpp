#pragma once
// Small helpers shared by `armbench run` and `armbench reproduce`: splitting --controllers,
// rebuilding the command line for the manifest, threshold checks with a printed table, and the
// optional renderings (a rendering failure is reported and never loses the numbers).
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/case_config.hpp"
#include "experiment/metrics.hpp"
#include "experiment/thresholds.hpp"

namespace armbench::experiment {

/// A command-line mistake that CLI11 cannot see (exit 1, like its own parse errors).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

std::vector<std::string> split_list(const std::string& comma_separated);
/// --controllers: comma-separated names, none empty, none twice; UsageError otherwise.
std::vector<std::string> parse_controller_list(const std::string& comma_separated);
/// argv as one line a POSIX shell reads back to the same argv (arguments quoted where needed).
std::string join_command_line(const std::vector<std::string>& argv);

/// Every file a run of `cfg` reads: the case file, the URDF, the actuator file and, when given,
/// the learned-state directory (for the --out policy: none of them may lie inside --out).
std::vector<std::filesystem::path> case_input_paths(const CaseConfig& cfg,
                                                    const std::optional<std::filesystem::path>& state_dir);

/// Checks `rows` of `case_name` against the thresholds file; prints the table to `out`. Bounds of
/// controllers that did not run (`run --controllers`) are skipped and counted; a missing row of a
/// controller that ran fails. A thresholds file that checks nothing for this run is a ConfigError
/// (the gate must never pass by checking nothing). Returns the number of failed bounds.
int check_and_print_thresholds(const Thresholds& t, const std::string& case_name, const std::vector<MetricsRow>& rows,
                               const std::vector<std::string>& controllers_run, std::ostream& out);
/// Before a run: ConfigError when `t` has no bound for `case_name` and any of `controllers`.
void check_thresholds_cover(const Thresholds& t, const std::string& case_name,
                            const std::vector<std::string>& controllers);
/// ConfigError naming a case of `t` that is not in `known` (reproduce: case1..case3).
void check_threshold_cases(const Thresholds& t, const std::vector<std::string>& known);

}  // namespace armbench::experiment
