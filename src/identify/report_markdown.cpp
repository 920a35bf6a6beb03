// report.md of an identification (see report.hpp).
#include <cmath>

#include "identify/report_parts.hpp"

namespace armbench::identify::report_detail {
namespace {

std::string parameters_table(const ReportInputs& in) {
  std::string s =
      "| parameter | keys | scale | bounds | start | result | at a bound | determined by the data |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < in.spec->parameters.size(); ++i) {
    const FitParameter& p = in.spec->parameters[i];
    const SensitivityRow* row = row_of(in, i);
    std::string bounds;
    if (p.discrete()) {
      bounds = "choices:";
      for (const std::string& c : p.choice_names) bounds.append(" ").append(c);
    } else {
      bounds.append("[").append(fmt(p.lower)).append(", ").append(fmt(p.upper)).append("]");
    }
    s += "| " + p.name + " | " + keys_text(p) + (p.proportional ? " (proportional)" : "") + " | " +
         (p.discrete()  ? "choice"
          : p.log_scale ? "log"
                        : "linear") +
         " | " + bounds + " | " + value_text(p, in.start_values[i]) + " | " + value_text(p, in.best_values[i]) + " | " +
         (at_bound(p, in.best_values[i]) ? "**yes**" : "no") + " | " +
         (p.discrete()             ? "see the combinations"
          : row && row->determined ? "yes"
                                   : "**no**") +
         " |\n";
  }
  return s;
}

std::string sensitivity_table(const ReportInputs& in) {
  std::string s =
      "| parameter | objective increase, others held | objective increase, others re-fitted | determined | most "
      "collinear with (cosine) |\n"
      "|---|---|---|---|---|\n";
  for (const SensitivityRow& r : in.sensitivity)
    s += "| " + in.spec->parameters[r.parameter].name + " | " + fmt(r.alone) + " | " + fmt(r.profile) + " | " +
         (r.determined ? "yes" : "**no**") + " | " +
         (r.most_correlated.empty() ? std::string("-") : r.most_correlated + " (" + fmt(r.correlation) + ")") + " |\n";
  return s;
}

std::string fit_table(const ReportInputs& in) {
  std::string s =
      "| target | experiment | cycle | channel | kind | target | before | after |\n|---|---|---|---|---|---|---|---|\n";
  for (const FitRow& r : fit_rows(in))
    s += "| " + std::to_string(r.target + 1) + " | " + r.experiment + " | " + std::to_string(r.cycle) + " | " +
         r.channel + " | " + r.kind + " | " + fmt(r.target_value) + " | " + fmt(r.before) + " | " + fmt(r.after) +
         " |\n";
  return s;
}

}  // namespace

std::string report_markdown(const ReportInputs& in) {
  const IdentifySpec& spec = *in.spec;
  const SearchResult& r = in.search;
  std::string s = "# Identification: " + spec.file.filename().string() + "\n\n";
  s += "Starting model: `" + spec.actuators_file.filename().string() +
       "`; identified model: `model.actuators.yaml`.\n\n";
  if (!spec.overrides.empty()) {
    s += "Overrides (`--set`, on every experiment's case and the starting model):";
    for (const std::string& t : experiment::override_texts(spec.overrides)) s += " `" + t + "`";
    s += ".\n\n";
  }
  s += "Objective (sum of squared residuals, evaluator.hpp): **" + fmt(in.before.objective) + "** before, **" +
       fmt(in.after.objective) + "** after";
  if (!in.before.valid) s += " (the starting model was penalised: " + in.before.failure + ")";
  s += ". " + std::to_string(r.history.size()) + " evaluations (" + std::to_string(r.from_checkpoint) +
       " answered by the cache: repeated points, or a resumed checkpoint); history in `history.csv`, figure "
       "`objective_history.png` (scripts/plot --identify).\n\n";
  s += "Optimizer: " + std::to_string(spec.optimizer.design) + " design points per combination, then " +
       std::to_string(spec.optimizer.starts) + " local " + spec.optimizer.local + " runs of at most " +
       std::to_string(spec.optimizer.local_evaluations) + " evaluations; seed " + std::to_string(spec.optimizer.seed) +
       ".\n\n## Parameters\n\n" + parameters_table(in);
  if (in.space->combinations() > 1) {
    s += "\n## Combinations of the discrete choices\n\n| combination | choices | best objective |\n|---|---|---|\n";
    for (std::size_t c = 0; c < in.space->combinations(); ++c)
      s += "| " + std::to_string(c) + " | " + in.space->combination_label(c) + " | " + fmt(r.combination_best[c]) +
           (c == r.best_combination ? " (chosen)" : "") + " |\n";
  }
  s += "\n## Fit per target\n\nMetric targets: the published value and ours; time series: the RMS of the recorded "
       "channel, and the RMS of ours - recorded before and after (fit_series_<n>.csv, figure fit_series_<n>.png).\n\n" +
       fit_table(in);
  s += "\n## Identifiability (at the result)\n\nThe objective increase when a parameter changes by " +
       fmt(100.0 * spec.identifiability.relative_change) +
       " %, with the other continuous parameters held, and re-fitted to compensate (Gauss-Newton, residual "
       "Jacobian by central differences). A parameter is determined by the data when the re-fitted increase is at "
       "least " +
       fmt(spec.identifiability.min_increase) + "; the others are free: the data do not say what they are.\n\n" +
       sensitivity_table(in);
  return s;
}

}  // namespace armbench::identify::report_detail
