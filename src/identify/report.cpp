// The identification report files (see report.hpp); report.md is in report_markdown.cpp.
#include "identify/report.hpp"

#include <cmath>
#include <cstdio>

#include "experiment/results_format.hpp"
#include "experiment/staging_dir.hpp"
#include "identify/report_parts.hpp"
#include "model/actuator_writer.hpp"

namespace armbench::identify {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

namespace report_detail {

std::string value_text(const FitParameter& p, double v) {
  if (!p.discrete()) return fmt(v);
  for (std::size_t i = 0; i < p.choices.size(); ++i)
    if (p.choices[i] == v) return p.choice_names[i];
  return fmt(v);
}

std::string keys_text(const FitParameter& p) {
  std::string s;
  for (std::size_t i = 0; i < p.keys.size(); ++i) s += (i ? " " : "") + p.keys[i];
  return s;
}

const SensitivityRow* row_of(const ReportInputs& in, std::size_t parameter) {
  for (const SensitivityRow& r : in.sensitivity)
    if (r.parameter == parameter) return &r;
  return nullptr;
}

bool at_bound(const FitParameter& p, double v) {
  if (p.discrete()) return false;
  const double span = p.upper - p.lower;
  return v - p.lower <= 1e-3 * span || p.upper - v <= 1e-3 * span;
}

std::vector<FitRow> fit_rows(const ReportInputs& in) {
  std::vector<FitRow> rows;
  const auto& targets = in.spec->targets;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const Target& target = targets[t];
    const std::string x = in.spec->experiments[target.experiment].name;
    const auto before = [&](std::size_t c) { return in.before.valid ? in.before.targets[t].channel_rms[c] : NAN; };
    const auto after = [&](std::size_t c) { return in.after.valid ? in.after.targets[t].channel_rms[c] : NAN; };
    if (target.kind == TargetKind::Metric) {
      rows.push_back({t, x, target.cycle, target.metric_channel.name, target.rms ? "rms_error" : "max_abs_error",
                      target.value, in.before.valid ? in.before.targets[t].ours : NAN,
                      in.after.valid ? in.after.targets[t].ours : NAN});
      continue;
    }
    for (std::size_t c = 0; c < target.channels.size(); ++c) {
      const std::vector<double>& rec = target.recorded.columns.at(target.channels[c].first.name);
      double ss = 0.0;
      for (double v : rec) ss += v * v;
      rows.push_back({t, x, target.cycle, target.channels[c].first.name, "timeseries_rms",
                      std::sqrt(ss / static_cast<double>(rec.size())), before(c), after(c)});
    }
  }
  return rows;
}

}  // namespace report_detail

namespace {

using namespace report_detail;

std::string parameters_csv(const ReportInputs& in) {
  std::string s = "name,keys,scale,lower,upper,start,result,at_bound,determined\n";
  for (std::size_t i = 0; i < in.spec->parameters.size(); ++i) {
    const FitParameter& p = in.spec->parameters[i];
    const SensitivityRow* row = row_of(in, i);
    std::string bounds =
        p.discrete() ? "choice,," : std::string(p.log_scale ? "log," : "linear,") + fmt(p.lower) + "," + fmt(p.upper);
    s += p.name + "," + keys_text(p) + "," + bounds + "," + value_text(p, in.start_values[i]) + "," +
         value_text(p, in.best_values[i]) + "," + (at_bound(p, in.best_values[i]) ? "yes" : "no") + "," +
         (p.discrete() ? "see combinations.csv" : (row && row->determined ? "yes" : "no")) + "\n";
  }
  return s;
}

std::string history_csv(const ReportInputs& in) {
  std::string s = "evaluation,phase,combination,objective,best_so_far";
  for (const FitParameter& p : in.spec->parameters) s += "," + p.name;
  s += "\n";
  double best = INFINITY;
  std::size_t n = 0;
  for (const HistoryEntry& h : in.search.history) {
    best = std::min(best, h.objective);
    s += std::to_string(++n) + "," + h.phase + "," + std::to_string(h.combination) + "," + fmt(h.objective) + "," +
         fmt(best);
    const std::vector<double> v = in.space->values(h.combination, h.x);
    for (std::size_t i = 0; i < v.size(); ++i) s.append(",").append(value_text(in.spec->parameters[i], v[i]));
    s += "\n";
  }
  return s;
}

std::string sensitivity_csv(const ReportInputs& in) {
  std::string s =
      "parameter,gradient_norm,objective_increase_alone,objective_increase_profile,determined,"
      "most_collinear_with,cosine\n";
  for (const SensitivityRow& r : in.sensitivity)
    s += in.spec->parameters[r.parameter].name + "," + fmt(r.gradient_norm) + "," + fmt(r.alone) + "," +
         fmt(r.profile) + "," + (r.determined ? "yes" : "no") + "," + r.most_correlated + "," + fmt(r.correlation) +
         "\n";
  return s;
}

std::string fit_csv(const ReportInputs& in) {
  std::string s = "target,experiment,cycle,channel,kind,target,before,after\n";
  for (const FitRow& r : fit_rows(in))
    s += std::to_string(r.target + 1) + "," + r.experiment + "," + std::to_string(r.cycle) + "," + r.channel + "," +
         r.kind + "," + fmt(r.target_value) + "," + fmt(r.before) + "," + fmt(r.after) + "\n";
  return s;
}

void write_series(const std::filesystem::path& dir, const ReportInputs& in) {
  const auto& targets = in.spec->targets;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const Target& target = targets[t];
    if (target.kind != TargetKind::TimeSeries) continue;
    std::string s = "t";
    for (const auto& [c, w] : target.channels)
      s.append(",")
          .append(c.name)
          .append("_recorded,")
          .append(c.name)
          .append("_before,")
          .append(c.name)
          .append("_after");
    s += "\n";
    const double rate = in.spec->experiments[target.experiment].config.control_rate_hz;
    for (std::size_t k = 0; k < target.recorded.t.size(); ++k) {
      const auto index = static_cast<std::size_t>(std::llround(target.recorded.t[k] * rate));
      s += fmt(target.recorded.t[k]);
      for (const auto& [c, w] : target.channels) {
        s.append(",").append(fmt(target.recorded.columns.at(c.name)[k]));
        s.append(",").append(in.before.valid ? fmt(channel_value(in.before.records[t], c, index)) : "nan");
        s.append(",").append(in.after.valid ? fmt(channel_value(in.after.records[t], c, index)) : "nan");
      }
      s += "\n";
    }
    experiment::write_file_atomically(dir / ("fit_series_" + std::to_string(t + 1) + ".csv"), s);
  }
}

}  // namespace

void write_report(const std::filesystem::path& dir, const ReportInputs& in) {
  const PlantValues fitted = in.evaluator->plant_values(in.best_values, 0);
  experiment::write_file_atomically(
      dir / "model.actuators.yaml",
      model::actuator_yaml(fitted.actuators,
                           {"Drive trains identified by `armbench identify " + in.spec->file.filename().string() + "`",
                            "from the starting model " + in.spec->actuators_file.filename().string() +
                                "; report.md in this directory says what the data determined."}));
  std::string options;
  for (const FitParameter& p : in.spec->parameters)
    for (const std::string& k : p.keys)
      if (k.rfind("plant.actuators.", 0) != 0) options += k + "," + fmt(get_plant_value(fitted, k)) + "\n";
  if (!options.empty()) experiment::write_file_atomically(dir / "plant_options.csv", "key,value\n" + options);
  experiment::write_file_atomically(dir / experiment::kIdentifyParametersFileName, parameters_csv(in));
  std::string combos = "combination,choices,best_objective\n";
  for (std::size_t c = 0; c < in.space->combinations(); ++c)
    combos +=
        std::to_string(c) + ",\"" + in.space->combination_label(c) + "\"," + fmt(in.search.combination_best[c]) + "\n";
  experiment::write_file_atomically(dir / "combinations.csv", combos);
  experiment::write_file_atomically(dir / experiment::kIdentifyHistoryFileName, history_csv(in));
  experiment::write_file_atomically(dir / experiment::kIdentifyFitFileName, fit_csv(in));
  experiment::write_file_atomically(dir / "sensitivity.csv", sensitivity_csv(in));
  write_series(dir, in);
  experiment::write_file_atomically(dir / experiment::kIdentifyReportFileName, report_markdown(in));
}

}  // namespace armbench::identify
