#pragma once
// Column names of the results CSVs, in one place: the writers (src/experiment), the renderer's
// reader (src/render) and the tests use these, scripts/plot and results/DATA.md spell the same
// names. Every quantity carries its unit in its name (ISO 80000 style "quantity_unit"), so a
// reader needs no data dictionary to know what a number is in.
//
// Time series (timeseries_<controller>_c<cycle>.csv, one row per 5 ms control sample):
//   t_s, then per joint J1..J6: J<i>_ref_<u>, J<i>_meas_<u>, J<i>_err_<u> (<u> = mm for the slide J1,
//   deg for J2..J6; err = ref - meas), J<i>_u_V, J<i>_u_fuzzy_V, J<i>_u_net_V (command and its
//   fuzzy / network parts, eq. 17), then for Cartesian cases X_ref_mm, X_meas_mm, X_err_mm, Y_..., Z_...
// metrics.csv: kMetricsColumns below (error unit per row in `error_unit`, voltages in V).
#include <string>
#include <string_view>

#include "common/robot_layout.hpp"
#include "common/units.hpp"

namespace armbench::csv_columns {

inline constexpr std::string_view kTime = "t_s";

/// "J3_err_deg", "J1_ref_mm": a joint quantity (ref, meas, err) in the joint's controller unit.
inline std::string quantity_name(std::string_view channel, std::string_view quantity, std::string_view unit) {
  std::string s;
  s.reserve(channel.size() + quantity.size() + unit.size() + 2);
  s.append(channel).append("_").append(quantity).append("_").append(unit);
  return s;
}
inline std::string joint_position(std::size_t joint, std::string_view quantity) {
  return quantity_name(kJointLabels[joint], quantity, units::controller_unit_name(kJointKinds[joint]));
}
/// "J3_u_V", "J3_u_fuzzy_V": a command quantity (u, u_fuzzy, u_net) of a joint, volts.
inline std::string joint_voltage(std::size_t joint, std::string_view quantity) {
  return quantity_name(kJointLabels[joint], quantity, "V");
}
/// "X_meas_mm": a tool-point coordinate (ref, meas, err), millimetres in the world frame.
inline std::string tool_position(std::string_view axis, std::string_view quantity) {
  return quantity_name(axis, quantity, "mm");
}

/// metrics.csv, one row per case x controller x cycle x channel. `reported` is true on the rows
/// the paper's comparison uses (Case 1: SOFC cycle 5, SFRBFNC cycle 2; otherwise cycle 1).
inline constexpr const char* kMetricsHeader =
    "case,controller,cycle,reported,channel,error_unit,max_abs_error,rms_error,control_tv_V,control_max_abs_V";

/// claims.csv, one row per claim of the paper; holds is empty when the claim could not be evaluated.
inline constexpr const char* kClaimsHeader =
    "claim,case,channel,metric,statement,unit,sofc,sfrbfnc,sofc_cycle,sfrbfnc_cycle,holds";

}  // namespace armbench::csv_columns
