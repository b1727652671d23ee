#pragma once
// A local single-objective NLP solver, as the sweeps see it: one function from a scalarised
// problem and a starting point to a solution with its statistics. NLopt and Ipopt are each
// wrapped once behind this signature (nlopt_solver.hpp, ipopt_solver.hpp). An exception thrown
// by the problem inside a library callback is caught there, the library is stopped, and the same
// exception is rethrown after the library returns, message intact.
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ssmc/solvers/result.hpp"
#include "ssmc/solvers/scalarised_problem.hpp"

namespace ssmc::solvers {

// Second-order information for a Newton-type solver (Ipopt): the problem's exact Lagrangian
// Hessian where it declares one (else limited-memory), or always the limited-memory (L-BFGS)
// approximation.
enum class HessianChoice { exact, limited_memory };
// "exact" or "limited-memory"; anything else is refused naming the value and the choices.
HessianChoice parse_hessian_choice(std::string_view text);
std::string_view hessian_choice_name(HessianChoice choice);

// The multipliers of a solution (Ipopt: bound multipliers z_L, z_U and constraint multipliers
// lambda); empty when the solver does not report them.
struct Multipliers {
  std::vector<double> lower, upper, constraints;
  bool empty() const { return lower.empty(); }
};

struct LocalSolverSettings {
  int max_evaluations = 3000;        // NLopt: maxeval; Ipopt: max_iter
  double relative_tolerance = 1e-8;  // NLopt: ftol_rel/xtol_rel; Ipopt: tol
  double constraint_tolerance = 1e-8;
  HessianChoice hessian = HessianChoice::exact;  // Ipopt only
  // Ipopt: a primal-dual warm start from a neighbouring solve (the previous point of a sweep).
  // Used when its sizes match the problem (a constraint more or less: a primal start only).
  Multipliers dual_start;
};

struct LocalSolution {
  std::vector<double> x;
  double objective = 0.0;  // the scalarised objective at x
  std::string status;      // the library's exit status, in its words
  SolveOutcome outcome = SolveOutcome::failed;
  // The library reported success (feasibility is checked separately): NLopt's result > 0, which
  // includes an exhausted budget, Ipopt's converged or acceptable. The warm-start rule
  // (sweep.cpp) reads this flag, so its neighbours are those the library called successful.
  bool converged = false;
  int iterations = -1;
  long evaluations = 0;
  double seconds = 0.0;
  Multipliers multipliers;  // at x, where the solver reports them
};

using LocalSolver = std::function<LocalSolution(const ScalarisedProblem&, std::span<const double>,
                                                const LocalSolverSettings&)>;

}  // namespace ssmc::solvers
