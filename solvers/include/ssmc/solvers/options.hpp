#pragma once
// Settings shared by every offline solver. A solver reads the fields that concern it and ignores
// the others; validate() names every rule a field breaks.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ssmc/parameter_table.hpp"
#include "ssmc/solvers/local_solver.hpp"

namespace ssmc::solvers {

// pagmo::nsga2's own parameters (Deb, Pratap, Agarwal, Meyarivan, "A fast and elitist
// multiobjective genetic algorithm: NSGA-II", IEEE TEC 6(2), 2002): simulated binary crossover and
// polynomial mutation. The defaults are the paper's and pagmo's, with Deb's mutation rate 1/n.
struct Nsga2Parameters {
  double crossover_probability = 0.95;
  double crossover_distribution = 10.0;  // eta_c
  double mutation_probability = 0.0;     // 0: 1 / (decision variables), as Deb et al. advise
  double mutation_distribution = 50.0;   // eta_m
  void describe(FieldList& fields);
};

// pagmo::nspso's own parameters (Li, "A non-dominated sorting particle swarm optimizer for
// multiobjective optimization", GECCO 2003), pagmo 2.18's defaults.
struct NspsoParameters {
  double inertia = 0.6;                     // omega
  double cognitive = 2.0;                   // c1
  double social = 2.0;                      // c2
  double constriction = 1.0;                // chi
  double velocity_fraction = 0.5;           // v_coeff: largest speed / box width
  std::size_t leader_selection_range = 60;  // percent of the front the leader is drawn from
  std::string diversity = "crowding distance";
  void describe(FieldList& fields);
};

// MOPSO's own parameters (Coello Coello, Toscano Pulido, Salazar Lechuga, "Handling multiple
// objectives with particle swarm optimization", IEEE TEC 8(3), 2004, Secs. III-B and IV-E).
struct MopsoParameters {
  double inertia = 0.4;        // W
  std::size_t divisions = 30;  // of the adaptive grid, per objective
  double cube_fitness = 10.0;  // x of the hypercube fitness x / (members in it)
  double mutation_rate = 0.5;  // share of the iterations the mutation lasts
  void describe(FieldList& fields);
};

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
  // Each algorithm's own parameters, read as the tables nsga2 = {...}, nspso = {...},
  // mopso = {...} of a solver's options.
  Nsga2Parameters nsga2;
  NspsoParameters nspso;
  MopsoParameters mopso;

  // The fields a study or `ssmc solve` may set, with their docs and ranges (the one option
  // reader, ssmc/option_reader.hpp, reads them). Not here: seed (the cell's), warm_start and
  // objective_scales (made by the problem setup), hessian (an enum, read by name).
  void describe(FieldList& fields);
  // Throws std::invalid_argument naming the field, the value and the rule.
  void validate() const;
};

}  // namespace ssmc::solvers
