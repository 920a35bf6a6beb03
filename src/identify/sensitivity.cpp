// Sensitivity and identifiability from the residual Jacobian (see sensitivity.hpp).
#include "identify/sensitivity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "identify/search.hpp"

namespace armbench::identify {
namespace {

constexpr double kStep = 0.01;  ///< normalized: 1 % of the bound range (or of its log)

// d r / d x by central differences (one-sided at a bound), the 2n evaluations in parallel; a
// column whose evaluations were penalised stays zero (no information).
Eigen::MatrixXd residual_jacobian(const Evaluator& evaluator, const ParameterSpace& space, std::size_t combination,
                                  const std::vector<double>& x, int threads) {
  const std::size_t n = x.size();
  std::vector<std::vector<double>> points(2 * n, x);
  for (std::size_t i = 0; i < n; ++i) {
    points[2 * i][i] = std::min(1.0, x[i] + kStep);
    points[2 * i + 1][i] = std::max(0.0, x[i] - kStep);
  }
  std::vector<Evaluation> evals(points.size());
  parallel_for(points.size(), threads,
               [&](std::size_t k) { evals[k] = evaluator.evaluate(space.values(combination, points[k])); });
  std::size_t m = 0;
  for (const Evaluation& e : evals) m = std::max(m, e.residuals.size());
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Evaluation &plus = evals[2 * i], &minus = evals[2 * i + 1];
    if (!plus.valid || !minus.valid || plus.residuals.size() != m || minus.residuals.size() != m) continue;
    const double dx = points[2 * i][i] - points[2 * i + 1][i];
    for (std::size_t r = 0; r < m; ++r)
      jac(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = (plus.residuals[r] - minus.residuals[r]) / dx;
  }
  return jac;
}

// |J_i - J_o c|^2 with c the least-squares compensation by the other columns J_o.
double unexplained_by_others(const Eigen::MatrixXd& jac, Eigen::Index i) {
  const Eigen::VectorXd col = jac.col(i);
  if (jac.cols() < 2) return col.squaredNorm();
  Eigen::MatrixXd others(jac.rows(), jac.cols() - 1);
  for (Eigen::Index j = 0, c = 0; j < jac.cols(); ++j)
    if (j != i) others.col(c++) = jac.col(j);
  const Eigen::VectorXd coef = others.completeOrthogonalDecomposition().solve(col);
  return (col - others * coef).squaredNorm();
}

}  // namespace

std::vector<SensitivityRow> sensitivity(const Evaluator& evaluator, const ParameterSpace& space,
                                        std::size_t combination, const std::vector<double>& x,
                                        const IdentifiabilitySpec& spec, int threads) {
  const std::size_t n = space.continuous();
  std::vector<SensitivityRow> rows(n);
  if (n == 0) return rows;
  const Eigen::MatrixXd jac = residual_jacobian(evaluator, space, combination, x, threads);
  const auto& params = evaluator.spec().parameters;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    SensitivityRow& row = rows[i];
    row.parameter = space.continuous_indices()[i];
    const Eigen::VectorXd col = jac.col(ii);
    row.gradient_norm = col.norm();
    const double d = space.unit_step(i, space.to_value(i, x[i]), spec.relative_change);
    row.alone = col.squaredNorm() * d * d;
    row.profile = unexplained_by_others(jac, ii) * d * d;
    row.determined = row.profile >= spec.min_increase;
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::VectorXd other = jac.col(static_cast<Eigen::Index>(j));
      if (j == i || col.norm() == 0.0 || other.norm() == 0.0) continue;
      const double c = col.dot(other) / (col.norm() * other.norm());
      if (std::abs(c) > std::abs(row.correlation)) {
        row.correlation = c;
        row.most_correlated = params[space.continuous_indices()[j]].name;
      }
    }
  }
  return rows;
}

}  // namespace armbench::identify
