#pragma once
// Scripted baselines on the environment, which every solver must beat (issue 2, item 6):
//   hover  — stays where it starts, power at the C6/C7 bound;
//   greedy — flies toward the hover point with the best expected penalised secrecy rate (best
//            response to the other UAVs, searched on a grid of the region) at the
//            maximum-endurance speed, power at the C6/C7 bound, or off (P_min, 0 W) where the
//            expected secrecy rate is higher without jamming (it hurts Alice more than Eve);
//   random — uniform actions in [-1, 1]^4, seeded.
// The realised draws of a slot are unknown when the policy acts (docs/model.md), so "the C6/C7
// bound" is a chance constraint: the highest power whose interference exceeds I_0 with
// probability at most `violation_probability` under the U2V shadowing and Rician fading (their
// dB deviation approximated as Gaussian, its mean and spread computed once per scenario).
// The expected penalised secrecy of a candidate point multiplies the expected-channel secrecy rate
// by E[W_c] (Eq. 18's penalty factors weighted by those violation probabilities).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/parameter_table.hpp"
#include "ssmc/policy.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc {

// The scripted policies' options, declared once (describe) for the policy cell kind, its docs and
// the one option reader (option_reader.hpp).
struct PolicyOptions {
  double violation_probability = 0.05;  // of C6/C7 per vessel and slot at the chosen power
  std::size_t grid_points_xy = 17;      // greedy search grid per horizontal axis
  std::size_t grid_points_z = 3;
  void describe(FieldList& fields);
};

// Mean and standard deviation (dB) of 10 log10(ς²) + δ_UV, the deviation of the realised U2V gain
// from its expected-channel value; from a fixed-seed Monte Carlo of 20 000 draws.
struct U2vDeviation {
  double mean_db = 0.0;
  double std_db = 0.0;
};
U2vDeviation u2v_deviation(const U2vChannelParameters& channel);
// Back-off below I_0 (dB) of the expected interference for the given violation probability.
double chance_backoff_db(const U2vChannelParameters& channel, double violation_probability);

// Throws std::invalid_argument naming the known policies for an unknown name, and ScenarioError
// naming the option and its rule for an option out of its range.
std::unique_ptr<Policy> make_policy(std::string_view name, const PolicyOptions& options = {});
std::vector<std::string> policy_names();

// Highest power (dBm) keeping the expected-channel interference at every vessel `backoff_db` below
// I_0, for UAV `uav` at `position` with the other UAVs as they are in `env`, clipped to [P_min,
// P_max].
double expected_power_bound_dbm(const env::SsmcEnv& env, std::size_t uav,
                                const Eigen::Vector3d& position, double backoff_db);

}  // namespace ssmc
