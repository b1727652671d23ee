#include "ssmc/problem/problem.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace ssmc::problem {

double constraint_violation(const Bounds& bounds, const Evaluation& value,
                            std::span<const double> x) {
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, bounds.lower[i] - x[i]);
    worst = std::max(worst, x[i] - bounds.upper[i]);
  }
  for (double g : value.inequalities) worst = std::max(worst, g);
  if (std::any_of(value.inequalities.begin(), value.inequalities.end(),
                  [](double g) { return std::isnan(g); }))
    return std::numeric_limits<double>::infinity();
  return worst;
}

JacobianPattern dense_pattern(std::size_t rows, std::size_t cols) {
  JacobianPattern pattern;
  pattern.rows.reserve(rows * cols);
  pattern.cols.reserve(rows * cols);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      pattern.rows.push_back(i);
      pattern.cols.push_back(j);
    }
  return pattern;
}

namespace {

void check_entries(const JacobianPattern& pattern, std::size_t rows, std::size_t cols,
                   const std::string& where, const char* matrix) {
  if (pattern.rows.size() != pattern.cols.size())
    throw std::invalid_argument(where + " has " + std::to_string(pattern.rows.size()) +
                                " rows but " + std::to_string(pattern.cols.size()) +
                                " columns; they must pair up");
  std::unordered_set<std::size_t> seen;
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    const std::size_t i = pattern.rows[k], j = pattern.cols[k];
    if (i >= rows || j >= cols)
      throw std::invalid_argument(where + ": entry (" + std::to_string(i) + ", " +
                                  std::to_string(j) + ") lies outside the " + std::to_string(rows) +
                                  " x " + std::to_string(cols) + " " + matrix);
    if (!seen.insert(i * cols + j).second)
      throw std::invalid_argument(where + ": entry (" + std::to_string(i) + ", " +
                                  std::to_string(j) + ") is listed twice");
  }
}

}  // namespace

void check_pattern(const JacobianPattern& pattern, std::size_t rows, std::size_t cols,
                   const std::string& problem_name) {
  check_entries(pattern, rows, cols, "problem '" + problem_name + "': inequality Jacobian pattern",
                "Jacobian");
}

void check_hessian_pattern(const HessianPattern& pattern, std::size_t dimension,
                           const std::string& problem_name) {
  const std::string where = "problem '" + problem_name + "': Lagrangian Hessian pattern";
  check_entries(pattern, dimension, dimension, where, "Hessian");
  for (std::size_t k = 0; k < pattern.size(); ++k)
    if (pattern.cols[k] > pattern.rows[k])
      throw std::invalid_argument(where + ": entry (" + std::to_string(pattern.rows[k]) + ", " +
                                  std::to_string(pattern.cols[k]) +
                                  ") lies above the diagonal; list the lower triangle only");
}

Eigen::MatrixXd finite_difference_jacobian(const Problem& problem, std::span<const double> x,
                                           double step) {
  const std::size_t n = problem.dimension();
  const std::size_t rows = problem.objective_count() + problem.inequality_count();
  Eigen::MatrixXd jacobian(rows, n);
  std::vector<double> probe(x.begin(), x.end());
  for (std::size_t j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    probe[j] = x[j] + h;
    const Evaluation plus = problem.evaluate(probe);
    probe[j] = x[j] - h;
    const Evaluation minus = problem.evaluate(probe);
    probe[j] = x[j];
    std::size_t r = 0;
    for (std::size_t i = 0; i < plus.objectives.size(); ++i, ++r)
      jacobian(r, j) = (plus.objectives[i] - minus.objectives[i]) / (2.0 * h);
    for (std::size_t i = 0; i < plus.inequalities.size(); ++i, ++r)
      jacobian(r, j) = (plus.inequalities[i] - minus.inequalities[i]) / (2.0 * h);
  }
  return jacobian;
}

}  // namespace ssmc::problem
