#pragma once
// Single-objective problems with known optima, written as generic problems with exact gradients.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ssmc/problem/problem.hpp"

namespace ssmc::solvers::testing {

// The NLopt tutorial (nlopt.readthedocs.io, "NLopt Tutorial"): minimise sqrt(x2) subject to
// x2 >= (a x1 + b)^3 for (a, b) = (2, 0) and (-1, 1). Optimum x = (1/3, 8/27), f = sqrt(8/27).
struct NloptTutorial {
  std::string name() const { return "nlopt_tutorial"; }
  std::size_t dimension() const { return 2; }
  std::size_t objective_count() const { return 1; }
  std::size_t inequality_count() const { return 2; }
  problem::Bounds bounds() const { return {{-10.0, 1e-6}, {10.0, 10.0}}; }
  problem::Evaluation evaluate(std::span<const double> x) const {
    return {{std::sqrt(x[1])}, {std::pow(2.0 * x[0], 3) - x[1], std::pow(-x[0] + 1.0, 3) - x[1]}};
  }
  problem::EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const {
    problem::EvaluationWithGradient out{evaluate(x), Eigen::MatrixXd(1, 2), Eigen::MatrixXd(2, 2)};
    out.objective_jacobian << 0.0, 0.5 / std::sqrt(x[1]);
    out.inequality_jacobian << 3.0 * 2.0 * std::pow(2.0 * x[0], 2), -1.0,
        3.0 * -1.0 * std::pow(-x[0] + 1.0, 2), -1.0;
    return out;
  }
};

// Hock & Schittkowski problem 71 (Ipopt's C++ example): minimise x1 x4 (x1 + x2 + x3) + x3
// subject to x1 x2 x3 x4 >= 25, sum x_i^2 = 40 (as two inequalities), 1 <= x <= 5.
// Optimum f = 17.0140173 at (1, 4.743, 3.821, 1.379).
struct Hs071 {
  std::string name() const { return "hs071"; }
  std::size_t dimension() const { return 4; }
  std::size_t objective_count() const { return 1; }
  std::size_t inequality_count() const { return 3; }
  problem::Bounds bounds() const {
    return {std::vector<double>(4, 1.0), std::vector<double>(4, 5.0)};
  }
  problem::Evaluation evaluate(std::span<const double> x) const {
    const double squares = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return {{x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]},
            {25.0 - x[0] * x[1] * x[2] * x[3], squares - 40.0, 40.0 - squares}};
  }
  problem::EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const {
    problem::EvaluationWithGradient out{evaluate(x), Eigen::MatrixXd(1, 4), Eigen::MatrixXd(3, 4)};
    out.objective_jacobian << x[3] * (2.0 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1.0,
        x[0] * (x[0] + x[1] + x[2]);
    out.inequality_jacobian.row(0) << -x[1] * x[2] * x[3], -x[0] * x[2] * x[3], -x[0] * x[1] * x[3],
        -x[0] * x[1] * x[2];
    out.inequality_jacobian.row(1) << 2.0 * x[0], 2.0 * x[1], 2.0 * x[2], 2.0 * x[3];
    out.inequality_jacobian.row(2) = -out.inequality_jacobian.row(1);
    return out;
  }
};

// HS071 with the Hessian of its Lagrangian (the one in Ipopt's own C++ example, here for the
// equality written as two inequalities), lower triangle row by row.
struct Hs071WithHessian : Hs071 {
  std::shared_ptr<int> hessian_calls = std::make_shared<int>(0);
  std::string name() const { return "hs071_hessian"; }
  problem::HessianPattern lagrangian_hessian_pattern() const {
    problem::HessianPattern p;
    for (std::size_t r = 0; r < 4; ++r)
      for (std::size_t c = 0; c <= r; ++c) {
        p.rows.push_back(r);
        p.cols.push_back(c);
      }
    return p;
  }
  std::vector<double> lagrangian_hessian(std::span<const double> x, std::span<const double> w,
                                         std::span<const double> l) const {
    ++*hessian_calls;
    const double sphere = 2.0 * (l[1] - l[2]);
    // (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3)
    return {w[0] * 2.0 * x[3] + sphere,
            w[0] * x[3] - l[0] * x[2] * x[3],
            sphere,
            w[0] * x[3] - l[0] * x[1] * x[3],
            -l[0] * x[0] * x[3],
            sphere,
            w[0] * (2.0 * x[0] + x[1] + x[2]) - l[0] * x[1] * x[2],
            w[0] * x[0] - l[0] * x[0] * x[2],
            w[0] * x[0] - l[0] * x[0] * x[1],
            sphere};
  }
};

// A problem whose evaluation throws once x[0] exceeds a threshold, to check that the message of
// an exception thrown inside a library callback survives the library.
struct ThrowsBeyond {
  double threshold = 0.5;
  std::string name() const { return "throws_beyond"; }
  std::size_t dimension() const { return 2; }
  std::size_t objective_count() const { return 1; }
  std::size_t inequality_count() const { return 1; }
  problem::Bounds bounds() const { return {{0.0, 0.0}, {1.0, 1.0}}; }
  problem::Evaluation evaluate(std::span<const double> x) const {
    if (x[0] > threshold)
      throw std::domain_error("model left its domain at x0=" + std::to_string(x[0]));
    return {{-x[0] - x[1]}, {x[1] - 0.9}};
  }
  problem::EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const {
    problem::EvaluationWithGradient out{evaluate(x), Eigen::MatrixXd(1, 2), Eigen::MatrixXd(1, 2)};
    out.objective_jacobian << -1.0, -1.0;
    out.inequality_jacobian << 0.0, 1.0;
    return out;
  }
};

// Hypervolume of a two-objective minimisation front against a reference point (the area the
// points dominate inside the reference box); points outside the box contribute nothing.
inline double hypervolume_2d(std::vector<std::vector<double>> points,
                             const std::vector<double>& reference) {
  std::erase_if(points,
                [&](const auto& p) { return !(p[0] < reference[0] && p[1] < reference[1]); });
  std::sort(points.begin(), points.end());
  double area = 0.0;
  double ceiling = reference[1];
  for (const auto& p : points) {
    if (p[1] >= ceiling) continue;
    area += (reference[0] - p[0]) * (ceiling - p[1]);
    ceiling = p[1];
  }
  return area;
}

}  // namespace ssmc::solvers::testing
