// Every registered solver on the SSMCMOP of one realisation of the default scenario (seed 6).
// Small budgets: these check properties, not quality.
#include <catch2/catch.hpp>
#include <iterator>
#include <sstream>
#include <string>

#include "ssmc/episode.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/solvers/detail/dominance.hpp"
#include "ssmc/solvers/offline_mode.hpp"
#include "ssmc/solvers/registry.hpp"
#include "ssmc/solvers/ssmcmop_setup.hpp"

using namespace ssmc;
using namespace ssmc::solvers;

namespace {
constexpr std::uint64_t kSeed = 6;

SolverOptions small_budget() {
  SolverOptions options;
  options.points = 3;
  options.max_evaluations_per_point = 150;
  options.budget_evaluations = 3000;
  options.population = 40;
  options.seed = 3;
  return options;
}
}  // namespace

TEST_CASE("on the SSMCMOP every solver returns a feasible front under the theoretical optimum",
          "[solvers][ssmcmop][slow]") {
  const std::string name = GENERATE(from_range(solver_names()));
  const Scenario scenario = default_scenario();
  const SsmcmopSetup setup = make_ssmcmop_setup(scenario, kSeed, small_budget());
  const double optimum = reference_rates(scenario, kSeed).optimal_mean_bps_hz;
  const SolverResult result = solve(name, setup.problem, setup.options);
  const auto front = result.front_points();
  std::size_t feasible = 0;
  for (const auto& p : result.points) feasible += p.feasible ? 1 : 0;
  INFO(name << ": " << result.points.size() << " points, " << feasible << " feasible, front "
            << front.size() << ", " << result.evaluations << " evaluations");
  if (name == "nlopt-cobyla") {
    // COBYLA's first simplex takes n + 1 = 161 evaluations, more than the 150 per point here: it
    // returns one of the simplex's vertices, feasible or not by chance. Its verdicts must still
    // be our own.
    REQUIRE(result.points.size() == 3);
    for (const auto& p : result.points)
      CHECK(p.feasible == (problem::Problem(setup.problem).constraint_violation(p.decision) <=
                           setup.options.feasibility_tolerance));
    return;
  }
  REQUIRE(!front.empty());
  for (const auto& p : front) {
    // Checked again here, straight on the problem, not through the solver's flag.
    CHECK(setup.problem.evaluate(p.decision).objectives == p.objectives);
    CHECK(problem::Problem(setup.problem).constraint_violation(p.decision) <= 1e-6);
    CHECK(-p.objectives[0] <= optimum);
  }
}

TEST_CASE("the Ipopt front dominates or equals the greedy baseline's point",
          "[solvers][ssmcmop][slow]") {
  const Scenario scenario = default_scenario();
  SolverOptions options = small_budget();
  options.points = 5;
  options.max_evaluations_per_point = 300;
  const SsmcmopSetup setup = make_ssmcmop_setup(scenario, kSeed, options);
  const std::vector<double> greedy{-setup.greedy.f1_secrecy_bps_hz, setup.greedy.f2_energy_j};
  const SolverResult result = solve("ipopt", setup.problem, setup.options);
  bool covered = false;
  for (const auto& p : result.front_points()) {
    INFO("point f1=" << -p.objectives[0] << " f2=" << p.objectives[1]);
    covered = covered || detail::dominates(p.objectives, greedy) || p.objectives == greedy;
  }
  INFO("greedy f1=" << setup.greedy.f1_secrecy_bps_hz << " f2=" << setup.greedy.f2_energy_j);
  CHECK(covered);
}

TEST_CASE("the SSMC front of a result carries every point, played, with its trajectory",
          "[solvers][ssmcmop]") {
  const Scenario scenario = default_scenario();
  SolverOptions options = small_budget();
  options.budget_evaluations = 200;
  const SsmcmopSetup setup = make_ssmcmop_setup(scenario, kSeed, options);
  const SolverResult result = solve("mopso", setup.problem, setup.options);
  const pareto::Front front = offline_front(result, scenario, kSeed, OfflineMode::clairvoyant);
  REQUIRE(front.points.size() == result.points.size());
  const pareto::Front back = pareto::parse_front_csv(pareto::format_front_csv(front));
  REQUIRE(back.points.size() == result.points.size());
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    INFO("point " << i << " violation " << result.points[i].constraint_violation);
    CHECK(*back.points[i].extra("mode") == "clairvoyant");
    REQUIRE(back.points[i].extra("violation_share") != nullptr);
    // Played on the realisation the clairvoyant solver saw: the same objectives where the point
    // could be flown as it is.
    if (result.points[i].feasible) {
      CHECK(back.points[i].objectives[0] == Approx(-result.points[i].objectives[0]).epsilon(1e-9));
      CHECK(back.points[i].feasible);
    }
    const std::string* decision = back.points[i].extra("decision");
    REQUIRE(decision != nullptr);
    std::istringstream in(*decision);
    std::vector<double> values{std::istream_iterator<double>(in), std::istream_iterator<double>()};
    CHECK(values == result.points[i].decision);
  }
}
