#pragma once
// The per-cycle time-series CSV (timeseries_<controller>_c<cycle>.csv), read by the renderer,
// scripts/plot and the hardware comparison.
//
// Inputs : a CycleRecord.
// Output : the columns of timeseries_header() (results_format.hpp): t, then for J1..J6:
//          J<i>_ref,J<i>_meas,J<i>_err,J<i>_u,J<i>_u_fuzzy,J<i>_u_net (mm or deg; volts), then for
//          Cartesian cases X_ref,X_meas,X_err,Y_...,Z_... (tool, mm), one value per column in that order.
//          Fixed "%.6f" formatting (checked std::to_chars, common/number_format.hpp), so identical
//          runs give identical bytes.
#include <filesystem>
#include <string>

#include "experiment/cycle_record.hpp"
#include "experiment/results_format.hpp"  // timeseries_header, timeseries_file_name

namespace armbench::experiment {

void write_timeseries_csv(const std::filesystem::path& file, const CycleRecord& record);

}  // namespace armbench::experiment
