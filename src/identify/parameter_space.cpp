// The normalized search space (see parameter_space.hpp).
#include "identify/parameter_space.hpp"

#include <algorithm>
#include <cmath>

namespace armbench::identify {

ParameterSpace::ParameterSpace(const std::vector<FitParameter>& parameters) : parameters_(&parameters) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].discrete()) {
      discrete_.push_back(i);
      combinations_ *= parameters[i].choices.size();
    } else {
      continuous_.push_back(i);
    }
  }
}

// Mixed radix: the first discrete parameter varies slowest.
std::size_t ParameterSpace::choice_of(std::size_t combination, std::size_t discrete_index) const {
  std::size_t stride = 1;
  for (std::size_t d = discrete_index + 1; d < discrete_.size(); ++d)
    stride *= (*parameters_)[discrete_[d]].choices.size();
  return (combination / stride) % (*parameters_)[discrete_[discrete_index]].choices.size();
}

double ParameterSpace::to_value(std::size_t c, double x) const {
  const FitParameter& p = (*parameters_)[continuous_[c]];
  if (x <= 0.0) return p.lower;  // the bounds exactly, whatever exp(log()) rounds to
  if (x >= 1.0) return p.upper;
  if (p.log_scale) return std::exp(std::log(p.lower) + x * (std::log(p.upper) - std::log(p.lower)));
  return p.lower + x * (p.upper - p.lower);
}

double ParameterSpace::to_unit(std::size_t c, double v) const {
  const FitParameter& p = (*parameters_)[continuous_[c]];
  if (p.log_scale) return (std::log(v) - std::log(p.lower)) / (std::log(p.upper) - std::log(p.lower));
  return (v - p.lower) / (p.upper - p.lower);
}

double ParameterSpace::unit_step(std::size_t c, double v, double relative) const {
  const FitParameter& p = (*parameters_)[continuous_[c]];
  if (p.log_scale) return std::log1p(relative) / (std::log(p.upper) - std::log(p.lower));
  return relative * std::abs(v) / (p.upper - p.lower);
}

std::vector<double> ParameterSpace::values(std::size_t combination, std::span<const double> x) const {
  std::vector<double> out(parameters_->size());
  for (std::size_t c = 0; c < continuous_.size(); ++c) out[continuous_[c]] = to_value(c, x[c]);
  for (std::size_t d = 0; d < discrete_.size(); ++d)
    out[discrete_[d]] = (*parameters_)[discrete_[d]].choices[choice_of(combination, d)];
  return out;
}

std::string ParameterSpace::combination_label(std::size_t combination) const {
  if (discrete_.empty()) return "-";
  std::string s;
  for (std::size_t d = 0; d < discrete_.size(); ++d) {
    const FitParameter& p = (*parameters_)[discrete_[d]];
    s += (d ? ", " : "") + p.name + "=" + p.choice_names[choice_of(combination, d)];
  }
  return s;
}

std::vector<double> ParameterSpace::start_values() const {
  std::vector<double> out;
  for (const FitParameter& p : *parameters_) out.push_back(p.start[0]);
  return out;
}

std::vector<double> ParameterSpace::start_x() const {
  std::vector<double> x;
  for (std::size_t c = 0; c < continuous_.size(); ++c)
    x.push_back(std::clamp(to_unit(c, (*parameters_)[continuous_[c]].start[0]), 0.0, 1.0));
  return x;
}

std::size_t ParameterSpace::start_combination() const {
  std::size_t combination = 0;
  for (std::size_t d = 0; d < discrete_.size(); ++d) {
    const FitParameter& p = (*parameters_)[discrete_[d]];
    const auto it = std::find(p.choices.begin(), p.choices.end(), p.start[0]);
    if (it == p.choices.end()) return 0;
    combination = combination * p.choices.size() + static_cast<std::size_t>(it - p.choices.begin());
  }
  return combination;
}

}  // namespace armbench::identify
