#pragma once
// A run directory (`armbench run` / armbench.run()) as one MATLAB .mat file (MAT 5, libmatio),
// for MATLAB and Octave users: load('results.mat') gives
//   metrics                 struct of metrics.csv's columns (numbers as double columns, text as
//                           cell arrays of char), one element per row
//   timeseries.<c>_c<n>     struct of timeseries_<c>_c<n>.csv's columns (double columns; t_s, J1_ref_mm, ...)
//   learned.<c>             char: the text of learned_<c>.txt (Controller.load_state reads it)
//   rule_tables.<c>         7 x 7 x P double: the fuzzy joints' rule tables (row: error label NB..PB,
//                           column: error-change label), for the controllers with a fuzzy law
// Inputs : the run directory, and the controllers' configurations of its case (for the tables).
// Output : the .mat file, written to a temporary name and renamed (nothing half-written).
// Errors : std::runtime_error naming the file (and the line of a malformed CSV row).
#include <filesystem>
#include <map>
#include <string>

#include "control/controller_params.hpp"

namespace armbench::exporting {

void write_run_mat(const std::filesystem::path& run_dir,
                   const std::map<std::string, control::ControllerConfig>& controllers,
                   const std::filesystem::path& mat_file);

}  // namespace armbench::exporting
