#pragma once
// Ipopt 3.11 (Waechter & Biegler, Math. Program. 106, 2006) behind the LocalSolver signature:
// a TNLP adapter with the problem's sparse Jacobian pattern, the problem's exact Lagrangian Hessian
// where it has one (LocalSolverSettings::hessian, the default; else the limited-memory L-BFGS
// approximation) and the MUMPS linear solver. Output is silenced.
#include <span>

#include "ssmc/solvers/local_solver.hpp"

namespace ssmc::solvers {

// Throws std::invalid_argument when the problem has no gradient or x0 has the wrong size;
// rethrows any exception thrown by the problem.
LocalSolution solve_with_ipopt(const ScalarisedProblem& problem, std::span<const double> x0,
                               const LocalSolverSettings& settings);

}  // namespace ssmc::solvers
