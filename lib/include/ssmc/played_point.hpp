#pragma once
// The one way a result becomes a row of an SSMC front. Every family ends in played episodes:
// policies and agents play them, offline solutions are replayed (clairvoyant) or played open loop
// (planned) in the environment of the same realisation (replay.hpp). The row carries the mean f1
// and f2 of the episodes, the verdict of the one feasibility rule (feasibility.hpp) and, beside
// it, the violation share, so that every front stores both.
//
// The verdict is the domain's; the row is the generic front format's (ssmc::pareto::FrontPoint),
// which the domain library cannot name (pareto is built on it). played_front_point is therefore a
// template on the row type, instantiated by its callers with pareto::FrontPoint.
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ssmc/episode.hpp"
#include "ssmc/feasibility.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc {

// The scenario column of every front row: ssmc::scenario_hash of the scenario (16 hex digits), the
// same whether it came from a file, a study grid point or the embedded defaults. It renders the
// whole scenario, so a caller that makes many rows of one scenario computes it once.
std::string scenario_key(const Scenario& scenario);

// The judgement of one or more played episodes of `solver` (named in errors).
struct PlayedPoint {
  double f1_secrecy_bps_hz = 0.0;  // mean over the episodes
  double f2_energy_j = 0.0;
  Feasibility verdict;  // the slots of all episodes pooled
  std::size_t episodes = 0;

  // The row's extra columns: violation_share, hard_violation_slots, slots, episodes.
  std::vector<std::pair<std::string, std::string>> extras() const;
};
// Throws std::invalid_argument without episodes.
PlayedPoint judge_played_point(std::span<const EpisodeResult> episodes, const Scenario& scenario,
                               const std::string& solver);

// The front row of played episodes; `key` is scenario_key(scenario).
template <class Row>
Row played_front_point(std::span<const EpisodeResult> episodes, const Scenario& scenario,
                       const std::string& key, const std::string& solver, std::uint64_t seed,
                       double weight = std::numeric_limits<double>::quiet_NaN()) {
  const PlayedPoint played = judge_played_point(episodes, scenario, solver);
  Row row;
  row.solver = solver;
  row.scenario = key;
  row.seed = seed;
  row.weight = weight;
  row.objectives = {played.f1_secrecy_bps_hz, played.f2_energy_j};
  row.feasible = played.verdict.feasible;
  row.extras = played.extras();
  return row;
}

}  // namespace ssmc
