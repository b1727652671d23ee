#include "ssmc/solvers/scalarised_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ssmc::solvers {

ScalarisedProblem::ScalarisedProblem(problem::Problem problem, std::vector<double> weights,
                                     std::vector<double> scales, std::vector<double> caps)
    : problem_(std::move(problem)),
      weights_(std::move(weights)),
      scales_(std::move(scales)),
      caps_(std::move(caps)) {
  const std::size_t m = problem_.objective_count();
  const std::string where = "scalarisation of '" + problem_.name() + "': ";
  if (weights_.size() != m || scales_.size() != m)
    throw std::invalid_argument(where + "weights (" + std::to_string(weights_.size()) +
                                ") and scales (" + std::to_string(scales_.size()) +
                                ") need one entry per objective (" + std::to_string(m) + ")");
  if (!caps_.empty() && caps_.size() != m)
    throw std::invalid_argument(where + "caps has " + std::to_string(caps_.size()) +
                                " entries, needs 0 or " + std::to_string(m));
  for (std::size_t i = 0; i < m; ++i) {
    if (!(std::isfinite(weights_[i]) && weights_[i] >= 0.0))
      throw std::invalid_argument(where + "weight " + std::to_string(i) + " = " +
                                  std::to_string(weights_[i]) + " must be finite and >= 0");
    if (!(std::isfinite(scales_[i]) && scales_[i] > 0.0))
      throw std::invalid_argument(where + "scale " + std::to_string(i) + " = " +
                                  std::to_string(scales_[i]) + " must be finite and > 0");
    if (!caps_.empty() && std::isfinite(caps_[i])) capped_.push_back(i);
  }
  pattern_ = problem_.inequality_jacobian_pattern();
  const std::size_t n = problem_.dimension();
  for (std::size_t k = 0; k < capped_.size(); ++k)
    for (std::size_t j = 0; j < n; ++j) {
      pattern_.rows.push_back(problem_.inequality_count() + k);
      pattern_.cols.push_back(j);
    }
}

void ScalarisedProblem::ensure(std::span<const double> x, bool with_gradient) const {
  if (cached_valid_ && (cached_has_gradient_ || !with_gradient) &&
      std::equal(x.begin(), x.end(), cached_x_.begin(), cached_x_.end()))
    return;
  cached_valid_ = false;
  if (with_gradient) {
    cached_ = problem_.evaluate_with_gradient(x);
  } else {
    cached_.value = problem_.evaluate(x);
  }
  ++evaluations_;
  cached_x_.assign(x.begin(), x.end());
  cached_has_gradient_ = with_gradient;
  cached_valid_ = true;
}

double ScalarisedProblem::objective(std::span<const double> x) const {
  ensure(x, false);
  double sum = 0.0;
  for (std::size_t i = 0; i < weights_.size(); ++i)
    if (weights_[i] != 0.0) sum += weights_[i] * cached_.value.objectives[i] / scales_[i];
  return sum;
}

void ScalarisedProblem::constraints(std::span<const double> x, std::span<double> out) const {
  ensure(x, false);
  const auto& g = cached_.value.inequalities;
  std::copy(g.begin(), g.end(), out.begin());
  for (std::size_t k = 0; k < capped_.size(); ++k) {
    const std::size_t i = capped_[k];
    out[g.size() + k] = (cached_.value.objectives[i] - caps_[i]) / scales_[i];
  }
}

void ScalarisedProblem::objective_gradient(std::span<const double> x, std::span<double> out) const {
  ensure(x, true);
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    if (weights_[i] == 0.0) continue;
    const double factor = weights_[i] / scales_[i];
    for (std::size_t j = 0; j < out.size(); ++j)
      out[j] += factor * cached_.objective_jacobian(static_cast<Eigen::Index>(i),
                                                    static_cast<Eigen::Index>(j));
  }
}

void ScalarisedProblem::constraint_jacobian(std::span<const double> x,
                                            std::span<double> out) const {
  ensure(x, true);
  const std::size_t n = dimension();
  const auto rows = static_cast<std::size_t>(cached_.inequality_jacobian.rows());
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t j = 0; j < n; ++j)
      out[r * n + j] =
          cached_.inequality_jacobian(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j));
  for (std::size_t k = 0; k < capped_.size(); ++k) {
    const std::size_t i = capped_[k];
    for (std::size_t j = 0; j < n; ++j)
      out[(rows + k) * n + j] =
          cached_.objective_jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) /
          scales_[i];
  }
}

}  // namespace ssmc::solvers

namespace ssmc::solvers {

void ScalarisedProblem::constraint_jacobian_values(std::span<const double> x,
                                                   std::span<double> out) const {
  ensure(x, true);
  const auto rows = static_cast<std::size_t>(cached_.inequality_jacobian.rows());
  for (std::size_t k = 0; k < pattern_.size(); ++k) {
    const std::size_t r = pattern_.rows[k];
    const auto j = static_cast<Eigen::Index>(pattern_.cols[k]);
    out[k] = r < rows
                 ? cached_.inequality_jacobian(static_cast<Eigen::Index>(r), j)
                 : cached_.objective_jacobian(static_cast<Eigen::Index>(capped_[r - rows]), j) /
                       scales_[capped_[r - rows]];
  }
}

}  // namespace ssmc::solvers

namespace ssmc::solvers {

std::vector<double> ScalarisedProblem::lagrangian_hessian(
    std::span<const double> x, double objective_factor, std::span<const double> multipliers) const {
  std::vector<double> objective_weights(weights_.size());
  for (std::size_t i = 0; i < weights_.size(); ++i)
    objective_weights[i] = objective_factor * weights_[i] / scales_[i];
  const std::size_t m = problem_.inequality_count();
  for (std::size_t k = 0; k < capped_.size(); ++k)
    objective_weights[capped_[k]] += multipliers[m + k] / scales_[capped_[k]];
  return problem_.lagrangian_hessian(x, objective_weights, multipliers.first(m));
}

}  // namespace ssmc::solvers
