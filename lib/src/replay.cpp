#include "ssmc/replay.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>

#include "ssmc/problem/ssmcmop.hpp"

namespace ssmc {

namespace {
class ReplayPolicy : public Policy {
 public:
  ReplayPolicy(const std::vector<double>& decision, std::string label)
      : decision_(decision), label_(std::move(label)) {}
  std::string name() const override { return label_; }
  void begin_episode(const env::SsmcEnv&, std::uint64_t) override {}
  std::vector<double> act(const env::SsmcEnv& env) override {
    const std::size_t t = env.slot() + 1, U = env.uav_count();
    std::vector<double> action;
    const Scenario& s = env.scenario();
    const auto& reg = s.region;
    for (std::size_t u = 0; u < U; ++u) {
      const std::size_t i = problem::Ssmcmop::index(t, u, U);
      // Onto the bounds (C1-C4) first: interior-point solvers may return points a relative 1e-8
      // outside them, which the environment would clip and flag as leaving the region.
      const Eigen::Vector3d target(std::clamp(decision_[i], reg.x_min_m, reg.x_max_m),
                                   std::clamp(decision_[i + 1], reg.y_min_m, reg.y_max_m),
                                   std::clamp(decision_[i + 2], reg.z_min_m, reg.z_max_m));
      env::UavCommand c;
      c.displacement_m = target - env.uav_position()[u];
      c.power_dbm = std::clamp(decision_[i + 3], s.uav.power_min_dbm, s.uav.power_max_dbm);
      const auto a = env.encode(c);
      action.insert(action.end(), a.begin(), a.end());
    }
    return action;
  }

 private:
  const std::vector<double>& decision_;
  std::string label_;
};
}  // namespace

EpisodeResult replay_decision(const Scenario& scenario, std::uint64_t seed,
                              const std::vector<double>& decision, const std::string& label) {
  env::SsmcEnv env(scenario);
  if (decision.size() != 4 * env.max_episode_steps() * env.uav_count())
    throw std::invalid_argument(fmt::format(
        "replay_decision: decision vector has {} entries, the scenario needs 4 T U = {}",
        decision.size(), 4 * env.max_episode_steps() * env.uav_count()));
  ReplayPolicy policy(decision, label);
  EpisodeResult episode = run_episode(env, policy, seed);
  constexpr double kFlown_m = 1e-3;
  for (const auto& slot : episode.slots) {
    bool unflown = false;
    for (std::size_t u = 0; u < slot.uav_position.size(); ++u) {
      const std::size_t i = problem::Ssmcmop::index(slot.slot, u, slot.uav_position.size());
      unflown = unflown || (slot.uav_position[u] -
                            Eigen::Vector3d(decision[i], decision[i + 1], decision[i + 2]))
                                   .norm() > kFlown_m;
    }
    episode.unflown_slot.push_back(unflown);
  }
  return episode;
}

}  // namespace ssmc
