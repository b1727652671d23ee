#pragma once
// One played episode and its record: every family ends in episodes played in the environment
// (policies and agents act in it, offline solutions are replayed in it, replay.hpp), judged by the
// one feasibility rule (feasibility.hpp) and made a front row (played_point.hpp).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/policy.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc {

struct EpisodeResult {
  std::string policy;
  std::uint64_t seed = 0;
  double f1_secrecy_bps_hz = 0.0;  // mean secrecy rate over the slots
  double f2_energy_j = 0.0;        // mean UAV energy per slot (all UAVs)
  std::vector<double> reward_sum;  // sum of the reward vectors
  std::size_t c5_violations = 0, c6_violations = 0, c7_violations = 0, out_of_region_slots = 0;
  std::vector<env::SlotInfo> slots;
  // The played trajectory in the SSMCMOP layout of the same (scenario, seed).
  std::vector<double> decision_vector;
  // Replays of a decision vector (replay_decision): per slot, true when the flown position of
  // some UAV differs from the decision's by more than 1 mm (the move broke a speed limit or the
  // region, so the UAV could not fly it). Empty for other episodes.
  std::vector<bool> unflown_slot;
};

// Resets `env` to `seed` and lets `policy` act until the episode ends.
EpisodeResult run_episode(env::SsmcEnv& env, Policy& policy, std::uint64_t seed);

// An episode of the scripted policy named `policy` (make_policy, policies.hpp) on a fresh
// environment of `scenario`, with the default options or `options`.
struct PolicyOptions;
EpisodeResult run_policy_episode(const Scenario& scenario, std::string_view policy,
                                 std::uint64_t seed);
EpisodeResult run_policy_episode(const Scenario& scenario, std::string_view policy,
                                 std::uint64_t seed, const PolicyOptions& options);

}  // namespace ssmc
