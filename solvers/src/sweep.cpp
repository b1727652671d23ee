#include "ssmc/solvers/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace ssmc::solvers {

namespace {

std::vector<double> start_point(const problem::Problem& problem, const SolverOptions& options) {
  const auto& bounds = problem.bounds();
  if (options.warm_start.empty()) {
    std::vector<double> mid(problem.dimension());
    for (std::size_t j = 0; j < mid.size(); ++j) mid[j] = 0.5 * (bounds.lower[j] + bounds.upper[j]);
    return mid;
  }
  if (options.warm_start.size() != problem.dimension())
    throw std::invalid_argument("solver options: warm_start has " +
                                std::to_string(options.warm_start.size()) + " entries, problem '" +
                                problem.name() + "' has dimension " +
                                std::to_string(problem.dimension()));
  for (std::size_t j = 0; j < options.warm_start.size(); ++j)
    if (!(options.warm_start[j] >= bounds.lower[j] && options.warm_start[j] <= bounds.upper[j]))
      throw std::invalid_argument("solver options: warm_start entry " + std::to_string(j) + " = " +
                                  std::to_string(options.warm_start[j]) + " lies outside [" +
                                  std::to_string(bounds.lower[j]) + ", " +
                                  std::to_string(bounds.upper[j]) + "]");
  return options.warm_start;
}

LocalSolverSettings settings_of(const SolverOptions& options) {
  LocalSolverSettings settings;
  settings.max_evaluations = options.max_evaluations_per_point;
  settings.relative_tolerance = options.relative_tolerance;
  settings.hessian = options.hessian;
  // The solver aims a hundred times tighter than the check we apply afterwards.
  settings.constraint_tolerance = 0.01 * options.feasibility_tolerance;
  return settings;
}

std::string label(const char* name, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%s=%.6g", name, value);
  return text;
}

// Solves one scalarisation, checks the result with our own code and appends it.
// `duals`: the multipliers of the previous solve of the sweep (empty: a primal start), replaced
// by this solve's when it converged to a feasible point.
const SolvedPoint& solve_point(const problem::Problem& problem, const LocalSolver& solver,
                               ScalarisedProblem scalarised, std::span<const double> x0,
                               const SolverOptions& options, std::string point_label, double weight,
                               SolverResult& result, Multipliers& duals) {
  LocalSolverSettings settings = settings_of(options);
  settings.dual_start = std::move(duals);
  LocalSolution solution = solver(scalarised, x0, settings);
  const problem::Evaluation value = problem.evaluate(solution.x);
  SolvedPoint point;
  point.label = std::move(point_label);
  point.weight = weight;
  point.decision = solution.x;
  point.objectives = value.objectives;
  point.constraint_violation = problem::constraint_violation(problem.bounds(), value, solution.x);
  point.feasible = point.constraint_violation <= options.feasibility_tolerance;
  point.stats = {solution.status, solution.iterations, solution.evaluations + 1, solution.seconds,
                 solution.outcome};
  const bool good_neighbour = point.feasible && solution.converged;
  duals = good_neighbour ? std::move(solution.multipliers) : std::move(settings.dual_start);
  result.evaluations += point.stats.evaluations;
  result.points.push_back(std::move(point));
  return result.points.back();
}

void check_objective_count(const problem::Problem& problem) {
  if (problem.objective_count() > 2)
    throw std::invalid_argument("sweep: problem '" + problem.name() + "' has " +
                                std::to_string(problem.objective_count()) +
                                " objectives; the gradient sweeps handle one or two");
}

// The weight kept on the other objective where a scalarisation would drop it (a sweep's ends, the
// epsilon method's anchors), so that the point found is Pareto optimal, not only weakly: with a
// zero weight the other objective is whatever the solver stops at (at tau1 = 1 the energy of
// one Ipopt run was 148 J, of another 150 J, for the same secrecy).
constexpr double kAnchorSideWeight = 1e-3;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<double> objective_scales(const problem::Problem& problem, std::span<const double> x0,
                                     const SolverOptions& options) {
  if (!options.objective_scales.empty()) {
    if (options.objective_scales.size() != problem.objective_count())
      throw std::invalid_argument("solver options: objective_scales has " +
                                  std::to_string(options.objective_scales.size()) +
                                  " entries, problem has " +
                                  std::to_string(problem.objective_count()) + " objectives");
    for (double s : options.objective_scales)
      if (!(std::isfinite(s) && s > 0.0))
        throw std::invalid_argument("solver options: objective scale " + std::to_string(s) +
                                    " must be finite and > 0");
    return options.objective_scales;
  }
  std::vector<double> scales = problem.evaluate(x0).objectives;
  for (double& s : scales) s = std::abs(s) > 1e-9 && std::isfinite(s) ? std::abs(s) : 1.0;
  return scales;
}

namespace {

// What both gradient sweeps start from: the checked options, the start point, the objective
// scales measured there, and the clock.
struct SweepStart {
  std::chrono::steady_clock::time_point start;
  SolverResult result;
  std::vector<double> x;
  std::vector<double> scales;
};

SweepStart begin_sweep(const problem::Problem& problem, const SolverOptions& options) {
  options.validate();
  check_objective_count(problem);
  SweepStart begun{std::chrono::steady_clock::now(), {}, start_point(problem, options), {}};
  begun.result.problem = problem.name();
  begun.scales = objective_scales(problem, begun.x, options);
  return begun;
}

}  // namespace

SolverResult weighted_sum_sweep(const problem::Problem& problem, const LocalSolver& solver,
                                const SolverOptions& options) {
  SweepStart begun = begin_sweep(problem, options);
  auto& [start, result, x, scales] = begun;

  Multipliers duals;
  if (problem.objective_count() == 1) {
    solve_point(problem, solver, ScalarisedProblem(problem, {1.0}, scales), x, options, "single",
                1.0, result, duals);
    result.seconds = seconds_since(start);
    return result;
  }
  for (std::size_t k = 0; k < options.points; ++k) {
    const double tau = static_cast<double>(k) / static_cast<double>(options.points - 1);
    const SolvedPoint& point = solve_point(
        problem, solver,
        ScalarisedProblem(
            problem, {std::max(tau, kAnchorSideWeight), std::max(1.0 - tau, kAnchorSideWeight)},
            scales),
        x, options, label("tau1", tau), tau, result, duals);
    // An infeasible solution is a poor neighbour: the next solve starts where the last feasible
    // one ended.
    if (point.feasible) x = point.decision;
  }
  result.seconds = seconds_since(start);
  return result;
}

SolverResult epsilon_constraint_sweep(const problem::Problem& problem, const LocalSolver& solver,
                                      const SolverOptions& options) {
  options.validate();
  check_objective_count(problem);
  if (problem.objective_count() == 1) return weighted_sum_sweep(problem, solver, options);
  SweepStart begun = begin_sweep(problem, options);
  auto& [start, result, x, scales] = begun;

  Multipliers duals;
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const SolvedPoint low =
      solve_point(problem, solver, ScalarisedProblem(problem, {kAnchorSideWeight, 1.0}, scales), x,
                  options, "anchor_f1", kNan, result, duals);
  const SolvedPoint high =
      solve_point(problem, solver, ScalarisedProblem(problem, {1.0, kAnchorSideWeight}, scales),
                  low.feasible ? std::span<const double>(low.decision) : std::span<const double>(x),
                  options, "anchor_f0", kNan, result, duals);
  if (!low.feasible && !high.feasible) {
    result.seconds = seconds_since(start);
    return result;  // nothing to sweep between; the two infeasible anchors are reported as such
  }
  const double eps_low = low.feasible ? low.objectives[1] : high.objectives[1];
  const double eps_high = high.feasible ? high.objectives[1] : low.objectives[1];
  x = low.feasible ? low.decision : high.decision;
  duals = {};  // the last solve was the other anchor, and a cap adds a constraint
  // The caps lie strictly between the anchors' f2: a cap equal to an anchor's own f2 asks for
  // that anchor again, with the constraint active at a point the solver cannot move off (it ran
  // into max_iter there), while the anchors are already on the front.
  for (std::size_t k = 0; k < options.points; ++k) {
    const double eps = eps_low + (eps_high - eps_low) * static_cast<double>(k + 1) /
                                     static_cast<double>(options.points + 1);
    const std::vector<double> caps{std::numeric_limits<double>::infinity(), eps};
    const SolvedPoint& point =
        solve_point(problem, solver, ScalarisedProblem(problem, {1.0, 0.0}, scales, caps), x,
                    options, label("eps", eps), eps, result, duals);
    if (point.feasible) x = point.decision;
  }
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace ssmc::solvers
