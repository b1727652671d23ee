#pragma once
// The generic multi-objective problem that every offline solver takes: one problem interface,
// many solvers. A user problem is a plain type that satisfies MultiObjectiveProblem;
// Problem wraps any such type by value. Gradients are an optional ability, detected through the
// DifferentiableProblem concept rather than inherited.
//
// Conventions, for every problem:
//   * every objective is minimised (a maximised quantity enters negated, e.g. -f1 of the SSMCMOP);
//   * inequality constraints are g_i(x) <= 0; a point is feasible when every g_i(x) <= tolerance
//     and lower <= x <= upper;
//   * Jacobians are dense, row i holding d(objective_i)/dx (resp. d(g_i)/dx). A problem may also
//     declare which entries of its inequality Jacobian can be nonzero (SparseJacobianProblem):
//     solvers that take sparse Jacobians (Ipopt) then pass only those to their linear algebra.
//   * a problem may also give the Hessian of its Lagrangian  sum_i w_i f_i + sum_j l_j g_j  for
//     any weights w and multipliers l (HessianProblem), as the lower triangle of a sparse
//     symmetric matrix; a Newton-type solver (Ipopt) then needs no quasi-Newton approximation.
#include <Eigen/Core>
#include <concepts>
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ssmc::problem {

struct Bounds {
  std::vector<double> lower;
  std::vector<double> upper;
};

struct Evaluation {
  std::vector<double> objectives;    // minimised
  std::vector<double> inequalities;  // feasible where <= 0
};

struct EvaluationWithGradient {
  Evaluation value;
  Eigen::MatrixXd objective_jacobian;   // objective_count x dimension
  Eigen::MatrixXd inequality_jacobian;  // inequality_count x dimension
};

// Structural nonzeros of an inequality Jacobian: entry k is (rows[k], cols[k]), in any order and
// without repeats; an entry not listed is zero at every x.
struct JacobianPattern {
  std::vector<std::size_t> rows, cols;
  std::size_t size() const { return rows.size(); }
};

// Every entry of a rows x cols matrix, row-major.
JacobianPattern dense_pattern(std::size_t rows, std::size_t cols);

// Structural nonzeros of the lower triangle (rows[k] >= cols[k]) of a symmetric n x n matrix.
using HessianPattern = JacobianPattern;

template <class P>
concept MultiObjectiveProblem = requires(const P& p, std::span<const double> x) {
  { p.name() } -> std::convertible_to<std::string>;
  { p.dimension() } -> std::convertible_to<std::size_t>;
  { p.objective_count() } -> std::convertible_to<std::size_t>;
  { p.inequality_count() } -> std::convertible_to<std::size_t>;
  { p.bounds() } -> std::convertible_to<Bounds>;
  { p.evaluate(x) } -> std::same_as<Evaluation>;
};

template <class P>
concept DifferentiableProblem = MultiObjectiveProblem<P> &&
    requires(const P& p, std::span<const double> x) {
  { p.evaluate_with_gradient(x) } -> std::same_as<EvaluationWithGradient>;
};

template <class P>
concept SparseJacobianProblem = DifferentiableProblem<P> && requires(const P& p) {
  { p.inequality_jacobian_pattern() } -> std::same_as<JacobianPattern>;
};

template <class P>
concept HessianProblem = DifferentiableProblem<P> &&
    requires(const P& p, std::span<const double> x, std::span<const double> weights,
             std::span<const double> multipliers) {
  { p.lagrangian_hessian_pattern() } -> std::same_as<HessianPattern>;
  // Values in the order of lagrangian_hessian_pattern(); weights has objective_count() entries,
  // multipliers inequality_count().
  { p.lagrangian_hessian(x, weights, multipliers) } -> std::same_as<std::vector<double>>;
};

// Throws std::invalid_argument when an entry lies outside the rows x cols matrix or repeats.
void check_pattern(const JacobianPattern& pattern, std::size_t rows, std::size_t cols,
                   const std::string& problem_name);
// The same for a Hessian pattern, which must also lie in the lower triangle.
void check_hessian_pattern(const HessianPattern& pattern, std::size_t dimension,
                           const std::string& problem_name);

// Largest violation of bounds and inequality constraints at x (0 when feasible). Solvers use this
// to check every point they return with our own code, never trusting a library's feasibility flag.
double constraint_violation(const Bounds& bounds, const Evaluation& value,
                            std::span<const double> x);

// Value-type wrapper of any MultiObjectiveProblem. Copies share the (immutable) problem.
class Problem {
 public:
  template <MultiObjectiveProblem P>
  requires(!std::same_as<std::remove_cvref_t<P>, Problem>)
      Problem(P problem)  // NOLINT(google-explicit-constructor): a Problem is any such type
      : self_(std::make_shared<Model<P>>(std::move(problem))) {}

  std::string name() const { return self_->name(); }
  std::size_t dimension() const { return self_->dimension(); }
  std::size_t objective_count() const { return self_->objective_count(); }
  std::size_t inequality_count() const { return self_->inequality_count(); }
  const Bounds& bounds() const { return self_->cached_bounds; }
  bool has_gradient() const { return self_->has_gradient(); }
  // The declared pattern of a SparseJacobianProblem, else every entry (dense_pattern).
  const JacobianPattern& inequality_jacobian_pattern() const { return self_->cached_pattern; }
  bool has_hessian() const { return self_->has_hessian(); }
  // The declared pattern of a HessianProblem (empty otherwise).
  const HessianPattern& lagrangian_hessian_pattern() const { return self_->cached_hessian_pattern; }

  // Throws std::invalid_argument when x has the wrong size.
  Evaluation evaluate(std::span<const double> x) const {
    check_size(x);
    return self_->evaluate(x);
  }
  // Throws std::logic_error when the wrapped problem has no gradient.
  EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const {
    check_size(x);
    return self_->evaluate_with_gradient(x);
  }
  // Throws std::logic_error when the wrapped problem has no Hessian, std::invalid_argument when
  // a span has the wrong size.
  std::vector<double> lagrangian_hessian(std::span<const double> x,
                                         std::span<const double> objective_weights,
                                         std::span<const double> multipliers) const {
    check_size(x);
    if (objective_weights.size() != objective_count() || multipliers.size() != inequality_count())
      throw std::invalid_argument("problem '" + name() + "': Lagrangian Hessian takes " +
                                  std::to_string(objective_count()) + " objective weights and " +
                                  std::to_string(inequality_count()) + " multipliers, got " +
                                  std::to_string(objective_weights.size()) + " and " +
                                  std::to_string(multipliers.size()));
    return self_->lagrangian_hessian(x, objective_weights, multipliers);
  }
  double constraint_violation(std::span<const double> x) const {
    return problem::constraint_violation(bounds(), evaluate(x), x);
  }

  // Access the wrapped problem when its type is known (nullptr otherwise).
  template <class P>
  const P* extract() const {
    auto* model = dynamic_cast<const Model<P>*>(self_.get());
    return model ? &model->problem : nullptr;
  }

 private:
  void check_size(std::span<const double> x) const {
    if (x.size() != dimension())
      throw std::invalid_argument(
          "problem '" + name() + "': decision vector has " + std::to_string(x.size()) +
          " entries, the problem has dimension " + std::to_string(dimension()));
  }

  struct Concept {
    virtual ~Concept() = default;
    virtual std::string name() const = 0;
    virtual std::size_t dimension() const = 0;
    virtual std::size_t objective_count() const = 0;
    virtual std::size_t inequality_count() const = 0;
    virtual bool has_gradient() const = 0;
    virtual Evaluation evaluate(std::span<const double> x) const = 0;
    virtual EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const = 0;
    virtual bool has_hessian() const = 0;
    virtual std::vector<double> lagrangian_hessian(std::span<const double> x,
                                                   std::span<const double> objective_weights,
                                                   std::span<const double> multipliers) const = 0;
    Bounds cached_bounds;
    JacobianPattern cached_pattern;
    HessianPattern cached_hessian_pattern;
  };

  template <class P>
  struct Model final : Concept {
    explicit Model(P p) : problem(std::move(p)) {
      this->cached_bounds = problem.bounds();
      if constexpr (SparseJacobianProblem<P>) {
        this->cached_pattern = problem.inequality_jacobian_pattern();
        check_pattern(this->cached_pattern, problem.inequality_count(), problem.dimension(),
                      problem.name());
      } else {
        this->cached_pattern = dense_pattern(problem.inequality_count(), problem.dimension());
      }
      if constexpr (HessianProblem<P>) {
        this->cached_hessian_pattern = problem.lagrangian_hessian_pattern();
        check_hessian_pattern(this->cached_hessian_pattern, problem.dimension(), problem.name());
      }
    }
    std::string name() const override { return problem.name(); }
    std::size_t dimension() const override { return problem.dimension(); }
    std::size_t objective_count() const override { return problem.objective_count(); }
    std::size_t inequality_count() const override { return problem.inequality_count(); }
    bool has_gradient() const override { return DifferentiableProblem<P>; }
    Evaluation evaluate(std::span<const double> x) const override { return problem.evaluate(x); }
    EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const override {
      if constexpr (DifferentiableProblem<P>) {
        return problem.evaluate_with_gradient(x);
      } else {
        throw std::logic_error("problem '" + problem.name() + "' provides no gradient");
      }
    }
    bool has_hessian() const override { return HessianProblem<P>; }
    std::vector<double> lagrangian_hessian(std::span<const double> x,
                                           std::span<const double> objective_weights,
                                           std::span<const double> multipliers) const override {
      if constexpr (HessianProblem<P>) {
        return problem.lagrangian_hessian(x, objective_weights, multipliers);
      } else {
        throw std::logic_error("problem '" + problem.name() + "' provides no Hessian");
      }
    }
    P problem;
  };

  std::shared_ptr<const Concept> self_;
};

// Central finite-difference Jacobians (objectives stacked over inequalities), for gradient checks.
Eigen::MatrixXd finite_difference_jacobian(const Problem& problem, std::span<const double> x,
                                           double step = 1e-6);

}  // namespace ssmc::problem
