#pragma once
// Local sensitivity and identifiability at the optimum, from the residual Jacobian.
//
// J = d r / d x by central differences (step h in normalized units, one-sided at a bound), the
// 2n evaluations in parallel. With obj = sum r^2 the Gauss-Newton Hessian is H = 2 J^T J; for the
// change d_i (normalized) that moves parameter i by the factor (1 + relative_change):
//   alone    = (J^T J)_ii d_i^2             objective increase, the other parameters held,
//   profile  = |J_i - J_o c|^2 d_i^2         the increase when the others (columns J_o) re-fit to
//                                           compensate (c: least squares; the Schur complement of
//                                           J^T J in i; 0 when the others can mimic it),
// a parameter is "determined" by the data when profile >= min_increase. The cosine between
// Jacobian columns names the parameter each one trades off against most.
//
// Inputs : the evaluator, the space, the best combination and point, the identifiability spec.
// Outputs: one SensitivityRow per continuous parameter (spec order of the continuous ones).
#include <string>
#include <vector>

#include "identify/evaluator.hpp"
#include "identify/parameter_space.hpp"

namespace armbench::identify {

struct SensitivityRow {
  std::size_t parameter = 0;   ///< index into spec.parameters
  double gradient_norm = 0.0;  ///< |d r / d x_i|
  double alone = 0.0, profile = 0.0;
  bool determined = false;
  std::string most_correlated;  ///< name of the parameter whose column is most collinear, "" if none
  double correlation = 0.0;
};

std::vector<SensitivityRow> sensitivity(const Evaluator& evaluator, const ParameterSpace& space,
                                        std::size_t combination, const std::vector<double>& x,
                                        const IdentifiabilitySpec& spec, int threads);

}  // namespace armbench::identify
