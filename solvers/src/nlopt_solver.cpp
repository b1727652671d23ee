#include "ssmc/solvers/nlopt_solver.hpp"

#include <chrono>
#include <exception>
#include <nlopt.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssmc::solvers {

std::string_view to_string(NloptAlgorithm algorithm) {
  switch (algorithm) {
    case NloptAlgorithm::slsqp:
      return "slsqp";
    case NloptAlgorithm::mma:
      return "mma";
    case NloptAlgorithm::cobyla:
      return "cobyla";
  }
  return "unknown";
}

namespace {

// What the C callbacks need. NLopt's C++ wrapper turns any exception from a callback into a bare
// NLOPT_FAILURE and loses its message, so the callbacks catch it here, keep it, and stop NLopt.
struct CallbackContext {
  const ScalarisedProblem* problem;
  nlopt::opt* optimizer;
  std::exception_ptr error;
};

double objective_callback(unsigned n, const double* x, double* grad, void* data) {
  auto* context = static_cast<CallbackContext*>(data);
  try {
    const std::span<const double> point(x, n);
    if (grad != nullptr) context->problem->objective_gradient(point, std::span<double>(grad, n));
    return context->problem->objective(point);
  } catch (...) {
    context->error = std::current_exception();
    context->optimizer->force_stop();
    return 0.0;
  }
}

void constraint_callback(unsigned m, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
  auto* context = static_cast<CallbackContext*>(data);
  try {
    const std::span<const double> point(x, n);
    context->problem->constraints(point, std::span<double>(result, m));
    if (grad != nullptr)
      context->problem->constraint_jacobian(point, std::span<double>(grad, std::size_t{m} * n));
  } catch (...) {
    context->error = std::current_exception();
    context->optimizer->force_stop();
  }
}

std::string result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval_reached";
    case nlopt::FTOL_REACHED:
      return "ftol_reached";
    case nlopt::XTOL_REACHED:
      return "xtol_reached";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval_reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime_reached";
    default:
      return "result_" + std::to_string(static_cast<int>(r));
  }
}

SolveOutcome outcome_of(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return SolveOutcome::converged;
    case nlopt::MAXEVAL_REACHED:
    case nlopt::MAXTIME_REACHED:
      return SolveOutcome::budget;
    case nlopt::ROUNDOFF_LIMITED:
      return SolveOutcome::stalled;
    default:
      return SolveOutcome::failed;
  }
}

}  // namespace

LocalSolution solve_with_nlopt(const ScalarisedProblem& problem, NloptAlgorithm algorithm,
                               std::span<const double> x0, const LocalSolverSettings& settings) {
  const std::size_t n = problem.dimension();
  if (x0.size() != n)
    throw std::invalid_argument("nlopt: start point has " + std::to_string(x0.size()) +
                                " entries, problem dimension is " + std::to_string(n));
  const bool needs_gradient = algorithm != NloptAlgorithm::cobyla;
  if (needs_gradient && !problem.has_gradient())
    throw std::invalid_argument("nlopt-" + std::string(to_string(algorithm)) + ": problem '" +
                                problem.problem().name() +
                                "' has no gradient; use nlopt-cobyla or a swarm solver");

  const nlopt::algorithm code = algorithm == NloptAlgorithm::slsqp ? nlopt::LD_SLSQP
                                : algorithm == NloptAlgorithm::mma ? nlopt::LD_MMA
                                                                   : nlopt::LN_COBYLA;
  nlopt::opt optimizer(code, static_cast<unsigned>(n));
  CallbackContext context{&problem, &optimizer, nullptr};
  const auto& bounds = problem.bounds();
  optimizer.set_lower_bounds(bounds.lower);
  optimizer.set_upper_bounds(bounds.upper);
  optimizer.set_min_objective(objective_callback, &context);
  if (problem.constraint_count() > 0)
    optimizer.add_inequality_mconstraint(
        constraint_callback, &context,
        std::vector<double>(problem.constraint_count(), settings.constraint_tolerance));
  optimizer.set_ftol_rel(settings.relative_tolerance);
  optimizer.set_xtol_rel(settings.relative_tolerance);
  optimizer.set_maxeval(settings.max_evaluations);

  // NLopt rejects a start point outside the bounds; the bounds are the problem's, so a start
  // point outside them is the caller's error, not something to clamp silently.
  for (std::size_t j = 0; j < n; ++j)
    if (x0[j] < bounds.lower[j] || x0[j] > bounds.upper[j])
      throw std::invalid_argument("nlopt: start point entry " + std::to_string(j) + " = " +
                                  std::to_string(x0[j]) + " lies outside its bounds [" +
                                  std::to_string(bounds.lower[j]) + ", " +
                                  std::to_string(bounds.upper[j]) + "]");

  LocalSolution solution;
  solution.x.assign(x0.begin(), x0.end());
  const long evaluations_before = problem.evaluations();
  const auto start = std::chrono::steady_clock::now();
  double value = 0.0;
  try {
    const nlopt::result r = optimizer.optimize(solution.x, value);
    solution.status = result_name(r);
    solution.outcome = outcome_of(r);
    solution.converged = r > 0;
  } catch (const nlopt::roundoff_limited&) {
    // x holds the best point found; NLopt says it could not make progress, which is a status.
    solution.status = "roundoff_limited";
    solution.outcome = SolveOutcome::stalled;
  } catch (const nlopt::forced_stop&) {
    if (context.error) std::rethrow_exception(context.error);
    solution.status = "forced_stop";
  } catch (const std::runtime_error&) {
    if (context.error) std::rethrow_exception(context.error);
    solution.status = "failure";
  }
  if (context.error) std::rethrow_exception(context.error);
  solution.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  solution.evaluations = problem.evaluations() - evaluations_before;
  solution.objective = problem.objective(solution.x);
  solution.iterations = -1;
  return solution;
}

}  // namespace ssmc::solvers
