#pragma once
// The two offline modes of every offline solver, and the one way their solutions become front
// rows.
//   clairvoyant — the solver sees the realisation of the seed whole (vessel tracks, every channel
//                 draw): the upper bound that no online policy can beat on that realisation, up to
//                 the solver's local optimality;
//   planned     — the solver sees only the forecast (ssmc/forecast.hpp: vessels on their planned
//                 routes at cruise speed, channels at their expected gains) with C6/C7 tightened
//                 by the chance back-off of planned_backoff_db; the paper's "traditional offline
//                 methods", which it argues fail in a dynamic sea.
// Either way the solution's trajectory is played open loop in the environment on the realised
// episode of the seed and judged by the one feasibility rule (ssmc/feasibility.hpp), like any
// played episode: its front row is ssmc::played_front_point of that episode.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ssmc/episode.hpp"
#include "ssmc/pareto/front.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/solvers/result.hpp"

namespace ssmc::solvers {

enum class OfflineMode { clairvoyant, planned };

std::string_view to_string(OfflineMode mode) noexcept;
// "clairvoyant" or "planned"; throws std::invalid_argument naming the value and both modes.
OfflineMode parse_offline_mode(std::string_view text);

// Per-vessel violation probability α / (Alices + Eves) (a union bound over the receivers of a
// slot), as the back-off of the expected-channel interference below I_0 (policies.hpp).
double planned_backoff_db(const Scenario& scenario);

// Every offline problem keeps C6/C7 this far (dB) inside I_0, so that a solution that meets them
// within the solvers' constraint tolerance still meets them exactly when it is played.
inline constexpr double kSolverInterferenceMarginDb = 0.01;

// The SSMCMOP the solver sees for (scenario, seed) in `mode`: C6/C7 tightened by the margin above,
// and in planned mode also by planned_backoff_db.
problem::Ssmcmop offline_problem(const Scenario& scenario, std::uint64_t seed, OfflineMode mode);

// A solution played on the realised episode of `seed`, and its front row (extras of
// played_front_point plus: mode, label, status, iterations, evaluations, seconds, violation (the
// solver's own problem's constraint violation) and decision (the 4 T U numbers)).
struct PlayedSolution {
  EpisodeResult episode;
  pareto::FrontPoint row;
};
// `key` is scenario_key(scenario) (played_point.hpp).
PlayedSolution play_solution(const Scenario& scenario, const std::string& key, std::uint64_t seed,
                             const SolvedPoint& point, const std::string& solver, OfflineMode mode);

// Every returned point of `result`, played: the SSMC front of an offline run.
pareto::Front offline_front(const SolverResult& result, const Scenario& scenario,
                            std::uint64_t seed, OfflineMode mode,
                            std::vector<EpisodeResult>* episodes = nullptr);

}  // namespace ssmc::solvers
