#pragma once
// The single-objective view of a multi-objective Problem that gradient solvers optimise:
//   minimise   sum_i weights[i] * f_i(x) / scales[i]
//   subject to g_j(x) <= 0                        (the problem's inequalities)
//              (f_k(x) - caps[k]) / scales[k] <= 0 for every finite caps[k]  (epsilon-constraint)
//              lower <= x <= upper.
// A weighted sum is caps = {} (or all +inf); the epsilon-constraint method of Haimes, Lasdon,
// Wismer (1971) is one weight on f_0 and a finite cap on f_1. Dividing by scales keeps both
// objectives O(1) so the weights mean what they say (Marler & Arora 2004, Sec. 3).
//
// Solvers query value, gradient and constraints at the same x in separate callbacks; the last
// evaluation is cached so the problem is evaluated once per point. Not thread-safe: one solve
// per object at a time.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "ssmc/problem/problem.hpp"

namespace ssmc::solvers {

class ScalarisedProblem {
 public:
  // Throws std::invalid_argument when weights/scales/caps do not have one entry per objective,
  // a scale is not positive and finite, or a weight is negative or not finite.
  ScalarisedProblem(problem::Problem problem, std::vector<double> weights,
                    std::vector<double> scales, std::vector<double> caps = {});

  const problem::Problem& problem() const { return problem_; }
  std::size_t dimension() const { return problem_.dimension(); }
  std::size_t constraint_count() const { return problem_.inequality_count() + capped_.size(); }
  const problem::Bounds& bounds() const { return problem_.bounds(); }
  bool has_gradient() const { return problem_.has_gradient(); }

  double objective(std::span<const double> x) const;
  // Writes constraint_count() values.
  void constraints(std::span<const double> x, std::span<double> out) const;
  // Writes dimension() values. Throws std::logic_error when the problem has no gradient.
  void objective_gradient(std::span<const double> x, std::span<double> out) const;
  // Row-major constraint_count() x dimension(). Throws std::logic_error without gradient.
  void constraint_jacobian(std::span<const double> x, std::span<double> out) const;
  // The structural nonzeros of the constraint Jacobian: the problem's pattern, then a dense row
  // per epsilon cap.
  const problem::JacobianPattern& constraint_jacobian_pattern() const { return pattern_; }
  // Writes constraint_jacobian_pattern().size() values, in the pattern's order.
  void constraint_jacobian_values(std::span<const double> x, std::span<double> out) const;

  bool has_hessian() const { return problem_.has_hessian(); }
  // The lower triangle of the Hessian of  objective_factor * objective + sum_j multipliers[j] *
  // constraint_j  (Ipopt's eval_h), in the order of hessian_pattern(): the problem's Lagrangian
  // Hessian with objective weights objective_factor w_i / s_i, plus multiplier / s_k on each
  // capped objective. Throws std::logic_error when the problem has no Hessian.
  const problem::HessianPattern& hessian_pattern() const {
    return problem_.lagrangian_hessian_pattern();
  }
  std::vector<double> lagrangian_hessian(std::span<const double> x, double objective_factor,
                                         std::span<const double> multipliers) const;

  // Problem evaluations so far (a value and a value-with-gradient count one each).
  long evaluations() const { return evaluations_; }

 private:
  void ensure(std::span<const double> x, bool with_gradient) const;

  problem::Problem problem_;
  std::vector<double> weights_;
  std::vector<double> scales_;
  std::vector<double> caps_;
  std::vector<std::size_t> capped_;  // objectives with a finite cap
  problem::JacobianPattern pattern_;

  mutable long evaluations_ = 0;
  mutable std::vector<double> cached_x_;
  mutable bool cached_valid_ = false;
  mutable bool cached_has_gradient_ = false;
  mutable problem::EvaluationWithGradient cached_;
};

}  // namespace ssmc::solvers
