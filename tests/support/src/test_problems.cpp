#include "ssmc/problem/test_problems.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ssmc::problem {

namespace {
constexpr double kPi = std::numbers::pi;
// d sqrt(f1)/d f1 is unbounded at 0; the gradient there is taken at the smallest positive f1.
constexpr double kTinyF1 = 1e-12;
}  // namespace

Zdt::Zdt(int id, std::size_t dimension) : id_(id), dimension_(dimension) {
  if (id < 1 || id > 3)
    throw std::invalid_argument("ZDT: id must be 1, 2 or 3, got " + std::to_string(id));
  if (dimension < 2)
    throw std::invalid_argument("ZDT: dimension must be >= 2, got " + std::to_string(dimension));
}

Bounds Zdt::bounds() const {
  return {std::vector<double>(dimension_, 0.0), std::vector<double>(dimension_, 1.0)};
}

Evaluation Zdt::evaluate(std::span<const double> x) const {
  const double f1 = x[0];
  double tail = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) tail += x[i];
  const double g = 1.0 + 9.0 * tail / static_cast<double>(dimension_ - 1);
  double h = 0.0;
  switch (id_) {
    case 1:
      h = 1.0 - std::sqrt(f1 / g);
      break;
    case 2:
      h = 1.0 - (f1 / g) * (f1 / g);
      break;
    default:
      h = 1.0 - std::sqrt(f1 / g) - (f1 / g) * std::sin(10.0 * kPi * f1);
      break;
  }
  return {{f1, g * h}, {}};
}

EvaluationWithGradient Zdt::evaluate_with_gradient(std::span<const double> x) const {
  EvaluationWithGradient out{evaluate(x), Eigen::MatrixXd::Zero(2, dimension_),
                             Eigen::MatrixXd(0, dimension_)};
  const double f1 = x[0];
  double tail = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) tail += x[i];
  const double gg = 1.0 + 9.0 * tail / static_cast<double>(dimension_ - 1);
  const double dg = 9.0 / static_cast<double>(dimension_ - 1);
  const double f1_safe = std::max(f1, kTinyF1);
  double df2_df1 = 0.0;
  double df2_dg = 0.0;
  switch (id_) {
    case 1:
      df2_df1 = -0.5 * std::sqrt(gg / f1_safe);
      df2_dg = 1.0 - 0.5 * std::sqrt(f1 / gg);
      break;
    case 2:
      df2_df1 = -2.0 * f1 / gg;
      df2_dg = 1.0 + (f1 / gg) * (f1 / gg);
      break;
    default:
      df2_df1 = -0.5 * std::sqrt(gg / f1_safe) - std::sin(10.0 * kPi * f1) -
                10.0 * kPi * f1 * std::cos(10.0 * kPi * f1);
      df2_dg = 1.0 - 0.5 * std::sqrt(f1 / gg);
      break;
  }
  out.objective_jacobian(0, 0) = 1.0;
  out.objective_jacobian(1, 0) = df2_df1;
  for (std::size_t i = 1; i < dimension_; ++i) out.objective_jacobian(1, i) = df2_dg * dg;
  return out;
}

double Zdt::true_front_f2(double f1) const {
  switch (id_) {
    case 1:
      return 1.0 - std::sqrt(f1);
    case 2:
      return 1.0 - f1 * f1;
    default:
      return 1.0 - std::sqrt(f1) - f1 * std::sin(10.0 * kPi * f1);
  }
}

Dtlz2::Dtlz2(std::size_t objective_count, std::size_t dimension)
    : objective_count_(objective_count), dimension_(dimension) {
  if (objective_count < 2)
    throw std::invalid_argument("DTLZ2: objective_count must be >= 2, got " +
                                std::to_string(objective_count));
  if (dimension < objective_count)
    throw std::invalid_argument("DTLZ2: dimension must be >= objective_count (" +
                                std::to_string(objective_count) + "), got " +
                                std::to_string(dimension));
}

Bounds Dtlz2::bounds() const {
  return {std::vector<double>(dimension_, 0.0), std::vector<double>(dimension_, 1.0)};
}

// f_m = (1 + g) * prod_{j < M-m} cos(x_j pi/2) * (m > 0 ? sin(x_{M-m} pi/2) : 1), m = 0..M-1,
// g = sum over the last n - M + 1 variables of (x_i - 0.5)^2.
Evaluation Dtlz2::evaluate(std::span<const double> x) const {
  const std::size_t m_count = objective_count_;
  double g = 0.0;
  for (std::size_t i = m_count - 1; i < dimension_; ++i) g += (x[i] - 0.5) * (x[i] - 0.5);
  Evaluation out{std::vector<double>(m_count), {}};
  for (std::size_t m = 0; m < m_count; ++m) {
    double f = 1.0 + g;
    for (std::size_t j = 0; j + 1 < m_count - m; ++j) f *= std::cos(x[j] * kPi / 2.0);
    if (m > 0) f *= std::sin(x[m_count - 1 - m] * kPi / 2.0);
    out.objectives[m] = f;
  }
  return out;
}

EvaluationWithGradient Dtlz2::evaluate_with_gradient(std::span<const double> x) const {
  const std::size_t m_count = objective_count_;
  EvaluationWithGradient out{evaluate(x), Eigen::MatrixXd::Zero(m_count, dimension_),
                             Eigen::MatrixXd(0, dimension_)};
  double g = 0.0;
  for (std::size_t i = m_count - 1; i < dimension_; ++i) g += (x[i] - 0.5) * (x[i] - 0.5);
  for (std::size_t m = 0; m < m_count; ++m) {
    // Angular factors of f_m and their derivatives, one per position variable.
    const std::size_t cos_count = m_count - 1 - m;
    auto factor = [&](std::size_t j, bool derivative) {
      const double a = x[j] * kPi / 2.0;
      if (j < cos_count) return derivative ? -std::sin(a) * kPi / 2.0 : std::cos(a);
      return derivative ? std::cos(a) * kPi / 2.0 : std::sin(a);
    };
    const std::size_t used = (m > 0) ? cos_count + 1 : cos_count;
    double angular = 1.0;
    for (std::size_t j = 0; j < used; ++j) angular *= factor(j, false);
    for (std::size_t j = 0; j < used; ++j) {
      double d = factor(j, true);
      for (std::size_t k = 0; k < used; ++k)
        if (k != j) d *= factor(k, false);
      out.objective_jacobian(m, j) = (1.0 + g) * d;
    }
    for (std::size_t i = m_count - 1; i < dimension_; ++i)
      out.objective_jacobian(m, i) = angular * 2.0 * (x[i] - 0.5);
  }
  return out;
}

}  // namespace ssmc::problem
