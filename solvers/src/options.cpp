#include "ssmc/solvers/options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace ssmc::solvers {

HessianChoice parse_hessian_choice(std::string_view text) {
  if (text == "exact") return HessianChoice::exact;
  if (text == "limited-memory") return HessianChoice::limited_memory;
  throw std::invalid_argument("hessian '" + std::string(text) +
                              "' is unknown; the choices are exact, limited-memory");
}

std::string_view hessian_choice_name(HessianChoice choice) {
  return choice == HessianChoice::exact ? "exact" : "limited-memory";
}

void Nsga2Parameters::describe(FieldList& f) {
  f.real("crossover_probability", crossover_probability,
         "chance that a pair is crossed (SBX); 0.95: Deb et al. 2002, pagmo's default", 0.0, 1.0);
  f.real("crossover_distribution", crossover_distribution,
         "eta_c of the simulated binary crossover; 10: pagmo's default", 1.0, 100.0);
  f.real("mutation_probability", mutation_probability,
         "chance per variable of polynomial mutation; 0: 1/n for n variables (Deb et al. 2002)",
         0.0, 1.0);
  f.real("mutation_distribution", mutation_distribution,
         "eta_m of the polynomial mutation; 50: pagmo's default", 1.0, 100.0);
}

void NspsoParameters::describe(FieldList& f) {
  f.real("inertia", inertia, "omega, the particle's inertia (Li 2003; pagmo's default 0.6)", 0.0,
         1.0);
  f.real("cognitive", cognitive, "c1, the pull toward the particle's best (pagmo's default 2)",
         0.0);
  f.real("social", social, "c2, the pull toward the leader (pagmo's default 2)", 0.0);
  f.real("constriction", constriction, "chi, the velocity's constriction (pagmo's default 1)", 0.0,
         1.0);
  f.real("velocity_fraction", velocity_fraction,
         "v_coeff, largest speed as a share of the box width (pagmo's default 0.5)", 0.0, 1.0);
  f.count("leader_selection_range", leader_selection_range,
          "percent of the best front the leader is drawn from (pagmo's default 60)", 1, 100);
  f.text("diversity", diversity, "diversity mechanism of the leader choice (pagmo's names)",
         {"crowding distance", "niche count", "max min"});
}

void MopsoParameters::describe(FieldList& f) {
  f.real("inertia", inertia, "W of the velocity update (Coello et al. 2004, Sec. III-B: 0.4)", 0.0);
  f.count("divisions", divisions, "divisions of the adaptive grid per objective (Sec. III-B: 30)",
          1, 1000);
  f.positive("cube_fitness", cube_fitness,
             "x of a hypercube's fitness x / members, the leader roulette (Sec. III-B: 10)");
  f.positive("mutation_rate", mutation_rate,
             "share of the iterations the mutation lasts (Sec. IV-E: 0.5)", 1.0);
}

void SolverOptions::describe(FieldList& f) {
  f.count("points", points, "weights (weighted sum) or epsilon values of a gradient sweep", 2);
  f.count("budget_evaluations", budget_evaluations,
          "problem evaluations of a swarm or evolutionary run", 4);
  f.count("population", population, "swarm or population size", 4);
  f.count("archive_size", archive_size, "external archive size", 2);
  f.positive("penalty_weight", penalty_weight,
             "NSGA-II/NSPSO: weight of every constraint violation (pagmo's weighted unconstrain)");
  f.integer("max_evaluations_per_point", max_evaluations_per_point,
            "per local solve: Ipopt max_iter, NLopt maxeval", 1);
  f.positive("relative_tolerance", relative_tolerance, "relative tolerance of a local solve");
  f.real("feasibility_tolerance", feasibility_tolerance,
         "largest constraint violation counted as feasible", 0.0);
  f.section("nsga2", nsga2, "NSGA-II's own parameters (Deb et al. 2002)");
  f.section("nspso", nspso, "NSPSO's own parameters (Li 2003)");
  f.section("mopso", mopso, "MOPSO's own parameters (Coello Coello et al. 2004)");
}

void SolverOptions::validate() const {
  // Each field's own range, from its declaration (describe); then the rules between fields.
  SolverOptions copy = *this;
  FieldList fields;
  copy.describe(fields);
  check_field_ranges(fields, "solver options");
  if (budget_evaluations < population)
    throw std::invalid_argument(fmt::format(
        "solver options.budget_evaluations = {}: must be >= solver options.population = {}",
        budget_evaluations, population));
  for (std::size_t k = 0; k < objective_scales.size(); ++k)
    if (!(std::isfinite(objective_scales[k]) && objective_scales[k] > 0.0))
      throw std::invalid_argument(fmt::format(
          "solver options.objective_scales[{}] = {}: must be > 0", k, objective_scales[k]));
}

}  // namespace ssmc::solvers
