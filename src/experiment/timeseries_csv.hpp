#pragma once
// The per-cycle time-series CSV (timeseries_<controller>_c<cycle>.csv), read by the renderer,
// scripts/plot and the hardware comparison.
//
// Inputs : a CycleRecord.
// Output : columns  t_s, then for J1..J6: J<i>_ref_<u>,J<i>_meas_<u>,J<i>_err_<u> (<u> = mm or deg),
//          J<i>_u_V,J<i>_u_fuzzy_V,J<i>_u_net_V, then for Cartesian cases X_ref_mm,X_meas_mm,X_err_mm,
//          Y_...,Z_... (tool point, mm); the names come from common/csv_columns.hpp.
//          Fixed "%.6f" formatting (std::to_chars), so identical runs give identical bytes.
#include <filesystem>
#include <string>

#include "experiment/cycle_record.hpp"

namespace armbench::experiment {

std::string timeseries_header(bool cartesian);
std::string timeseries_file_name(const std::string& controller, int cycle);
void write_timeseries_csv(const std::filesystem::path& file, const CycleRecord& record);

}  // namespace armbench::experiment
