#pragma once
// The search space of an identification: the continuous parameters scaled onto [0, 1] (linear or
// log between their bounds) and the combinations of the discrete choices.
//
// Inputs : the spec's FitParameters.
// Outputs: for a combination index and a point x in [0, 1]^n (n continuous parameters), the value
//          of every FitParameter in spec order (continuous: the value; discrete: the stored
//          choice); the starting model's point; the normalized step of a relative change.
#include <span>
#include <string>
#include <vector>

#include "identify/identify_spec.hpp"

namespace armbench::identify {

class ParameterSpace {
 public:
  explicit ParameterSpace(const std::vector<FitParameter>& parameters);

  std::size_t continuous() const { return continuous_.size(); }
  std::size_t combinations() const { return combinations_; }
  const std::vector<std::size_t>& continuous_indices() const { return continuous_; }

  std::vector<double> values(std::size_t combination, std::span<const double> x) const;
  /// "J3.amplifier.mode=velocity, ..." ("-" without discrete parameters).
  std::string combination_label(std::size_t combination) const;
  /// The starting model's values of every parameter (its own choice even when not listed).
  std::vector<double> start_values() const;
  /// The starting model's point (clamped into the bounds) and its combination (0 when the
  /// starting choice is not among the listed ones).
  std::vector<double> start_x() const;
  std::size_t start_combination() const;

  double to_value(std::size_t continuous_index, double x) const;
  double to_unit(std::size_t continuous_index, double value) const;
  /// The change of x that changes the parameter by the factor (1 + relative) at value v.
  double unit_step(std::size_t continuous_index, double v, double relative) const;

 private:
  std::size_t choice_of(std::size_t combination, std::size_t discrete_index) const;
  const std::vector<FitParameter>* parameters_;
  std::vector<std::size_t> continuous_, discrete_;
  std::size_t combinations_ = 1;
};

}  // namespace armbench::identify
