#pragma once
// A trained agent as an ssmc::Policy, so whatever plays policies on the environment (run_episode,
// trajectories, sweeps) plays agents too: deterministic (mean) actions, no learning.
#include <cstdint>
#include <string>
#include <vector>

#include "ssmc/drl/agent.hpp"
#include "ssmc/policies.hpp"

namespace ssmc::drl {

class AgentPolicy final : public Policy {
 public:
  explicit AgentPolicy(Agent& agent) : agent_(agent) {}
  std::string name() const override { return agent_.algorithm(); }
  void begin_episode(const env::SsmcEnv&, std::uint64_t seed) override {
    agent_.begin_episode(seed, false);
  }
  std::vector<double> act(const env::SsmcEnv& env) override {
    return agent_.act(env.observation(), false);
  }

 private:
  Agent& agent_;
};

}  // namespace ssmc::drl
