// NSGA-II and NSPSO through pagmo 2.18. See swarm.hpp for the constraint handling.
#include <chrono>
#include <memory>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/unconstrain.hpp>
#include <pagmo/types.hpp>
#include <stdexcept>
#include <string>

#include "ssmc/random.hpp"
#include "ssmc/solvers/detail/feasible_archive.hpp"
#include "ssmc/solvers/swarm.hpp"

namespace ssmc::solvers {

namespace {

struct Recorder {
  Recorder(problem::Problem p, double tolerance, std::size_t archive_size)
      : problem(std::move(p)), tolerance(tolerance), archive(archive_size) {}
  problem::Problem problem;
  double tolerance;
  detail::FeasibleArchive archive;
  long evaluations = 0;
};

// The pagmo user-defined problem: objectives then inequalities, as pagmo expects them. pagmo needs
// a default-constructible UDP, so the wrapped problem lives behind a shared pointer (which the
// copies pagmo makes also share, so every evaluation reaches the one recorder).
struct PagmoProblem {
  std::shared_ptr<Recorder> recorder;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const problem::Evaluation value = recorder->problem.evaluate(x);
    ++recorder->evaluations;
    if (problem::constraint_violation(recorder->problem.bounds(), value, x) <= recorder->tolerance)
      recorder->archive.offer(x, value.objectives);
    pagmo::vector_double f = value.objectives;
    f.insert(f.end(), value.inequalities.begin(), value.inequalities.end());
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {recorder->problem.bounds().lower, recorder->problem.bounds().upper};
  }
  pagmo::vector_double::size_type get_nobj() const { return recorder->problem.objective_count(); }
  pagmo::vector_double::size_type get_nic() const { return recorder->problem.inequality_count(); }
  std::string get_name() const { return recorder->problem.name(); }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
};

enum class PagmoAlgorithm { nsga2, nspso };

SolverResult run_pagmo(const problem::Problem& problem, const SolverOptions& options,
                       PagmoAlgorithm which) {
  options.validate();
  const char* name = which == PagmoAlgorithm::nsga2 ? "nsga2" : "nspso";
  if (problem.objective_count() < 2)
    throw std::invalid_argument(std::string(name) + ": problem '" + problem.name() +
                                "' has one objective; pagmo's " + name + " needs two or more");
  std::size_t population = options.population;
  // pagmo's NSGA-II needs a population that is a multiple of 4 (its tournament pairs).
  if (which == PagmoAlgorithm::nsga2 && population % 4 != 0)
    throw std::invalid_argument("nsga2: population = " + std::to_string(population) +
                                " must be a multiple of 4");
  if (!options.warm_start.empty() && options.warm_start.size() != problem.dimension())
    throw std::invalid_argument(
        std::string(name) + ": warm_start has " + std::to_string(options.warm_start.size()) +
        " entries, problem dimension is " + std::to_string(problem.dimension()));
  const auto start = std::chrono::steady_clock::now();
  auto recorder =
      std::make_shared<Recorder>(problem, options.feasibility_tolerance, options.archive_size);
  pagmo::problem constrained{PagmoProblem{recorder}};
  const pagmo::problem unconstrained =
      problem.inequality_count() == 0
          ? constrained
          : pagmo::problem{pagmo::unconstrain(
                constrained, "weighted",
                pagmo::vector_double(problem.inequality_count(), options.penalty_weight))};

  const auto seed = static_cast<unsigned>(derive_seed(options.seed, name) & 0xFFFFFFFFu);
  const bool seeded = !options.warm_start.empty();
  pagmo::population pop{unconstrained, population - (seeded ? 1 : 0), seed};
  if (seeded) pop.push_back(options.warm_start);

  const unsigned generations =
      static_cast<unsigned>((options.budget_evaluations - population) / population);
  const auto algorithm_seed = static_cast<unsigned>(derive_seed(options.seed, name, 1));
  // Each algorithm's own parameters (options.nsga2, options.nspso: their sources in options.hpp).
  const Nsga2Parameters& ga = options.nsga2;
  const NspsoParameters& ps = options.nspso;
  const double mutation = ga.mutation_probability > 0.0
                              ? ga.mutation_probability
                              : 1.0 / static_cast<double>(problem.dimension());
  pagmo::algorithm algorithm =
      which == PagmoAlgorithm::nsga2
          ? pagmo::algorithm{pagmo::nsga2(generations, ga.crossover_probability,
                                          ga.crossover_distribution, mutation,
                                          ga.mutation_distribution, algorithm_seed)}
          : pagmo::algorithm{pagmo::nspso(generations, ps.inertia, ps.cognitive, ps.social,
                                          ps.constriction, ps.velocity_fraction,
                                          static_cast<unsigned>(ps.leader_selection_range),
                                          ps.diversity, false, algorithm_seed)};
  if (generations > 0) pop = algorithm.evolve(pop);

  SolverResult result;
  result.solver = name;
  result.problem = problem.name();
  result.evaluations = recorder->evaluations;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (auto& point : recorder->archive.points()) {
    point.label = "archive";
    point.constraint_violation = problem.constraint_violation(point.decision);
    point.feasible = point.constraint_violation <= options.feasibility_tolerance;
    point.stats = {"generations=" + std::to_string(generations), static_cast<int>(generations),
                   result.evaluations, result.seconds};
    result.points.push_back(std::move(point));
  }
  return result;
}

}  // namespace

SolverResult solve_with_nsga2(const problem::Problem& problem, const SolverOptions& options) {
  return run_pagmo(problem, options, PagmoAlgorithm::nsga2);
}

SolverResult solve_with_nspso(const problem::Problem& problem, const SolverOptions& options) {
  return run_pagmo(problem, options, PagmoAlgorithm::nspso);
}

}  // namespace ssmc::solvers
