#pragma once
// Settings shared by every offline solver. A solver reads the fields that concern it and ignores
// the others; validate() names every rule a field breaks.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ssmc/solvers/local_solver.hpp"

namespace ssmc::solvers {

struct SolverOptions {
  // Gradient sweeps: number of weights (weighted sum) or of epsilon values (epsilon-constraint).
  std::size_t points = 11;
  // Swarm and evolutionary solvers: budget in function evaluations, population (swarm) size,
  // external archive size.
  std::size_t budget_evaluations = 20000;
  std::size_t population = 100;
  std::size_t archive_size = 100;
  std::uint64_t seed = 1;
  // NSGA-II/NSPSO: weight of every constraint violation in pagmo's "weighted" unconstrain.
  double penalty_weight = 100.0;
  // Starting point of the first gradient solve, and one member of every initial population.
  // Empty: the midpoint of the bounds (gradient solvers) / no seeded member (swarms).
  std::vector<double> warm_start;
  // Normalisation of the objectives in the scalarisations (f_i / scale_i). Empty: |f_i| at the
  // warm start (see docs/solvers.md for why and for the SSMCMOP choice).
  std::vector<double> objective_scales;
  // A returned point counts as feasible when our own constraint_violation() is at most this.
  double feasibility_tolerance = 1e-6;
  // Per local solve (one point of a sweep): evaluation/iteration cap and relative tolerance.
  int max_evaluations_per_point = 3000;
  double relative_tolerance = 1e-8;
  // Ipopt: the problem's exact Lagrangian Hessian where it has one, or limited-memory L-BFGS
  // (docs/solvers.md measures both on the SSMCMOP).
  HessianChoice hessian = HessianChoice::exact;

  // Throws std::invalid_argument naming the field, the value and the rule.
  void validate() const;
};

}  // namespace ssmc::solvers
