#pragma once
// Reads a recorded run (results/<case>/timeseries_<controller>_c<cycle>.csv, the shared-design
// columns of experiment/results_format.hpp) back for drawing: time, reference and measured joint positions, tool paths.
//
// Inputs : the CSV path, or a case directory + controller (+ cycle, default: the last one).
// Outputs: RunTimeseries in controller units (mm for J1, deg for J2..J6; tool point in mm), as
//          written. Joints without columns (a run that records only J1..J5) read as 0.
// Errors : RenderError naming the file, line and column (missing file, no t_s / J<i>_meas_<unit> column,
//          a cell that is not a finite number, a ragged row, no data rows).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/robot_layout.hpp"

namespace armbench::render {

using JointRow = std::array<double, kNumJoints>;

struct RunTimeseries {
  std::filesystem::path file;
  std::vector<double> t;                                   ///< s
  std::vector<JointRow> q_ref;                             ///< mm / deg
  std::vector<JointRow> q_meas;                            ///< mm / deg
  bool has_tool = false;                                   ///< the X/Y/Z columns were present (Cartesian cases)
  std::vector<std::array<double, 3>> tool_ref, tool_meas;  ///< mm, world frame
  std::size_t size() const { return t.size(); }
};

RunTimeseries read_run_timeseries(const std::filesystem::path& csv);

/// Cycles for which <case_dir>/timeseries_<controller>_c<N>.csv exists, ascending.
std::vector<int> recorded_cycles(const std::filesystem::path& case_dir, const std::string& controller);

/// The CSV of `controller` in `case_dir` at `cycle` (nullopt: the last recorded cycle).
/// Throws RenderError listing what the directory does contain when there is no such file.
std::filesystem::path timeseries_path(const std::filesystem::path& case_dir, const std::string& controller,
                                      std::optional<int> cycle);

}  // namespace armbench::render
