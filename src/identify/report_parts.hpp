#pragma once
// Shared pieces of the report writers (report.cpp, report_markdown.cpp).
#include <string>
#include <vector>

#include "identify/report.hpp"

namespace armbench::identify::report_detail {

struct FitRow {
  std::size_t target = 0;
  std::string experiment;
  int cycle = 1;
  std::string channel, kind;
  double target_value = 0.0, before = 0.0, after = 0.0;
};

std::vector<FitRow> fit_rows(const ReportInputs& in);
std::string value_text(const FitParameter& p, double v);
std::string keys_text(const FitParameter& p);
const SensitivityRow* row_of(const ReportInputs& in, std::size_t parameter);
bool at_bound(const FitParameter& p, double v);
std::string report_markdown(const ReportInputs& in);

}  // namespace armbench::identify::report_detail
