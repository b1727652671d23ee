#include "ssmc/episode.hpp"

#include "ssmc/policies.hpp"
#include "ssmc/problem/ssmcmop.hpp"

namespace ssmc {

EpisodeResult run_episode(env::SsmcEnv& env, Policy& policy, std::uint64_t seed) {
  EpisodeResult out;
  out.policy = policy.name();
  out.seed = seed;
  out.reward_sum.assign(env.reward_size(), 0.0);
  env.reset(seed);
  policy.begin_episode(env, seed);
  const std::size_t T = env.max_episode_steps();
  const std::size_t U = env.uav_count();
  out.decision_vector.resize(4 * T * U);
  bool done = false;
  while (!done) {
    const std::vector<double> action = policy.act(env);
    env::SsmcStep step = env.step(action);
    done = step.done();
    for (std::size_t k = 0; k < out.reward_sum.size(); ++k) out.reward_sum[k] += step.reward[k];
    const env::SlotInfo& info = step.info;
    out.f1_secrecy_bps_hz += info.secrecy_rate_bps_hz / static_cast<double>(T);
    out.f2_energy_j += info.energy_j / static_cast<double>(T);
    out.c5_violations += info.c5_violated;
    out.c6_violations += info.c6_violated;
    out.c7_violations += info.c7_violated;
    out.out_of_region_slots += info.out_of_region;
    for (std::size_t u = 0; u < U; ++u) {
      const std::size_t i = problem::Ssmcmop::index(info.slot, u, U);
      out.decision_vector[i] = info.uav_position[u].x();
      out.decision_vector[i + 1] = info.uav_position[u].y();
      out.decision_vector[i + 2] = info.uav_position[u].z();
      out.decision_vector[i + 3] = info.uav_power_dbm[u];
    }
    out.slots.push_back(std::move(step.info));
  }
  return out;
}

EpisodeResult run_policy_episode(const Scenario& scenario, std::string_view name,
                                 std::uint64_t seed, const PolicyOptions& options) {
  env::SsmcEnv env(scenario);
  auto policy = make_policy(name, options);
  return run_episode(env, *policy, seed);
}

EpisodeResult run_policy_episode(const Scenario& scenario, std::string_view name,
                                 std::uint64_t seed) {
  return run_policy_episode(scenario, name, seed, PolicyOptions{});
}

}  // namespace ssmc
