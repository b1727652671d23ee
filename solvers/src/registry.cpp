#include "ssmc/solvers/registry.hpp"

#include <stdexcept>

#include "ssmc/solvers/ipopt_solver.hpp"
#include "ssmc/solvers/nlopt_solver.hpp"
#include "ssmc/solvers/swarm.hpp"
#include "ssmc/solvers/sweep.hpp"

namespace ssmc::solvers {

namespace {

LocalSolver nlopt_local(NloptAlgorithm algorithm) {
  return
      [algorithm](const ScalarisedProblem& p, std::span<const double> x0,
                  const LocalSolverSettings& s) { return solve_with_nlopt(p, algorithm, x0, s); };
}

SolverFunction weighted_sum(LocalSolver local) {
  return [local](const problem::Problem& p, const SolverOptions& o) {
    return weighted_sum_sweep(p, local, o);
  };
}

SolverFunction epsilon_constraint(LocalSolver local) {
  return [local](const problem::Problem& p, const SolverOptions& o) {
    return epsilon_constraint_sweep(p, local, o);
  };
}

}  // namespace

const std::vector<SolverEntry>& solver_registry() {
  static const std::vector<SolverEntry> registry{
      {"ipopt",
       "weighted-sum sweep, Ipopt, the problem's exact Lagrangian Hessian where it has one (else "
       "L-BFGS), MUMPS",
       weighted_sum(solve_with_ipopt), false},
      {"nlopt-slsqp", "weighted-sum sweep, NLopt SLSQP",
       weighted_sum(nlopt_local(NloptAlgorithm::slsqp))},
      {"nlopt-mma", "weighted-sum sweep, NLopt MMA",
       weighted_sum(nlopt_local(NloptAlgorithm::mma))},
      {"nlopt-cobyla", "weighted-sum sweep, NLopt COBYLA (derivative-free)",
       weighted_sum(nlopt_local(NloptAlgorithm::cobyla))},
      {"eps-ipopt", "epsilon-constraint sweep, Ipopt", epsilon_constraint(solve_with_ipopt), false},
      {"nsga2", "NSGA-II (pagmo), weighted penalty", solve_with_nsga2},
      {"nspso", "NSPSO (pagmo), weighted penalty", solve_with_nspso},
      {"mopso", "MOPSO (Coello et al. 2004), feasibility rules", solve_with_mopso},
      {"mssa", "multi-objective salp swarm (Mirjalili et al. 2017), feasibility rules",
       solve_with_mssa},
  };
  return registry;
}

std::vector<std::string> solver_names() {
  std::vector<std::string> names;
  for (const auto& entry : solver_registry()) names.push_back(entry.name);
  return names;
}

const SolverEntry& find_solver(std::string_view name) {
  for (const auto& entry : solver_registry())
    if (entry.name == name) return entry;
  std::string known;
  for (const auto& entry : solver_registry()) known += (known.empty() ? "" : ", ") + entry.name;
  throw std::invalid_argument("solver '" + std::string(name) +
                              "' is unknown; known solvers: " + known);
}

SolverResult solve(std::string_view name, const problem::Problem& problem,
                   const SolverOptions& options) {
  const SolverEntry& entry = find_solver(name);
  SolverResult result = entry.solve(problem, options);
  result.solver = entry.name;
  return result;
}

}  // namespace ssmc::solvers
