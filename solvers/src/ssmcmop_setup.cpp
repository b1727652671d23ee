#include "ssmc/solvers/ssmcmop_setup.hpp"

#include <cmath>

#include "ssmc/episode.hpp"
#include "ssmc/reference_rates.hpp"

namespace ssmc::solvers {

SsmcmopSetup make_ssmcmop_setup(const Scenario& scenario, std::uint64_t seed, SolverOptions base,
                                OfflineMode mode) {
  problem::Ssmcmop mop = offline_problem(scenario, seed, mode);
  const problem::Problem wrapped = mop;
  if (mode == OfflineMode::planned) {
    base.warm_start = mop.hover_decision();
    const problem::Evaluation at_start = wrapped.evaluate(base.warm_start);
    double f1_ref = std::abs(at_start.objectives[0]);
    if (f1_ref < 1e-6) f1_ref = 1.0;
    base.objective_scales = {f1_ref, std::abs(at_start.objectives[1])};
    return {std::move(mop), EpisodeResult{}, std::move(base), mode};
  }
  EpisodeResult greedy = run_policy_episode(scenario, "greedy", seed);
  // The greedy trajectory where it is feasible on the realised channels, else hovering.
  base.warm_start =
      !greedy.decision_vector.empty() &&
              wrapped.constraint_violation(greedy.decision_vector) <= base.feasibility_tolerance
          ? greedy.decision_vector
          : mop.hover_decision();
  double f1_ref = std::abs(greedy.f1_secrecy_bps_hz);
  if (f1_ref < 1e-6) f1_ref = reference_rates(scenario, seed).optimal_mean_bps_hz;
  base.objective_scales = {f1_ref, greedy.f2_energy_j};
  return {std::move(mop), std::move(greedy), std::move(base), mode};
}

}  // namespace ssmc::solvers
