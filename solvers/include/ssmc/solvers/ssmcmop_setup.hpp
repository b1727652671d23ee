#pragma once
// How the offline solvers are set up on the SSMCMOP of one realisation, in one place so the CLI,
// the sweeps, the tests and the benchmark agree:
//   * the problem: offline_problem(scenario, seed, mode) (offline_mode.hpp);
//   * warm start, clairvoyant: the `greedy` baseline's trajectory when it is feasible on the
//     realised channels (then every sweep starts from a feasible point and every swarm has a
//     feasible member), else Ssmcmop::hover_decision() (stay at the start, power at the realised
//     C6/C7 bound or off). Planned: the hover decision of the forecast problem (the greedy
//     trajectory would carry the realised vessel tracks into the plan);
//   * normalisation f1_ref, f2_ref of the weighted sum: clairvoyant, |f1| and f2 of the `greedy`
//     baseline episode on the same (scenario, seed) — the point every solver must beat, so
//     tau1 = 0.5 weighs "as much secrecy as greedy" against "as much energy as greedy" (where
//     greedy's secrecy rate is below 1e-6 bit/s/Hz the theoretical optimum's mean is used
//     instead); planned, |f1| and f2 of the warm start on the forecast (1 bit/s/Hz where |f1| is
//     below 1e-6).
#include <cstdint>
#include <string>

#include "ssmc/episode.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/solvers/offline_mode.hpp"
#include "ssmc/solvers/options.hpp"
#include "ssmc/solvers/result.hpp"

namespace ssmc::solvers {

struct SsmcmopSetup {
  problem::Ssmcmop problem;
  EpisodeResult greedy;   // the greedy baseline on the realised episode (clairvoyant only)
  SolverOptions options;  // `base` with warm_start and objective_scales filled in
  OfflineMode mode = OfflineMode::clairvoyant;
};

SsmcmopSetup make_ssmcmop_setup(const Scenario& scenario, std::uint64_t seed,
                                SolverOptions base = {},
                                OfflineMode mode = OfflineMode::clairvoyant);

}  // namespace ssmc::solvers
