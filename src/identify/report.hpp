#pragma once
// The output directory of `armbench identify` (written into a staging directory by the caller).
//
// Inputs : ReportInputs (the spec, the space, the evaluations before and after, the search, the
//          sensitivity table).
// Outputs (all deterministic text, "%.9g" numbers):
//   model.actuators.yaml   the identified drive trains: a complete actuator file (every command loads it)
//   plant_options.csv      fitted plant options (key,value), when the spec fits any
//   parameters.csv         name,keys,scale,lower,upper,start,result,at_bound,determined
//   combinations.csv       combination,choices,best_objective (one row per combination of choices)
//   history.csv            evaluation,phase,combination,objective,best_so_far,<every parameter>
//   fit.csv                target,experiment,cycle,channel,kind,target,before,after
//                          (metric: published and ours; timeseries: RMS of the recorded channel,
//                          RMS of ours - recorded before and after)
//   sensitivity.csv        parameter,gradient_norm,objective_increase_alone,objective_increase_profile,
//                          determined,most_collinear_with,cosine
//   fit_series_<n>.csv     per time-series target n: t,<ch>_recorded,<ch>_before,<ch>_after
//   report.md              the same as tables, with the objective before / after
#include <filesystem>
#include <vector>

#include "identify/evaluator.hpp"
#include "identify/parameter_space.hpp"
#include "identify/search.hpp"
#include "identify/sensitivity.hpp"

namespace armbench::identify {

struct ReportInputs {
  const IdentifySpec* spec = nullptr;
  const ParameterSpace* space = nullptr;
  const Evaluator* evaluator = nullptr;
  std::vector<double> start_values, best_values;
  Evaluation before, after;
  SearchResult search;
  std::vector<SensitivityRow> sensitivity;
};

void write_report(const std::filesystem::path& dir, const ReportInputs& in);

/// "%.9g"
std::string fmt(double v);

}  // namespace armbench::identify
