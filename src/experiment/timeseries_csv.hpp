#pragma once
// The per-cycle time-series CSV (timeseries_<controller>_c<cycle>.csv), read by the renderer,
// scripts/plot and the hardware comparison.
//
// Inputs : a CycleRecord.
// Output : the columns of timeseries_header() (results_format.hpp): t_s, then for J1..J6:
//          J<i>_ref_<u>,J<i>_meas_<u>,J<i>_err_<u> (<u> = mm for J1, deg for J2..J6),
//          J<i>_u_V,J<i>_u_fuzzy_V,J<i>_u_net_V, then for Cartesian cases X_ref_mm,X_meas_mm,X_err_mm,
//          Y_...,Z_... (tool point, mm), one value per column in that order.
//          Fixed "%.6f" formatting (checked std::to_chars,
//          common/number_format.hpp), so identical runs give identical bytes.
#include <filesystem>
#include <string>

#include "experiment/cycle_record.hpp"
#include "experiment/results_format.hpp"  // timeseries_header, timeseries_file_name

namespace armbench::experiment {

void write_timeseries_csv(const std::filesystem::path& file, const CycleRecord& record);

}  // namespace armbench::experiment
