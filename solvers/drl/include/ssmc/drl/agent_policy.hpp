#pragma once
// A trained agent as an ssmc::Policy, so whatever plays policies on the environment (run_episode,
// trajectories, sweeps) plays agents too: deterministic (mean) actions, no learning.
#include <cstdint>
#include <string>
#include <vector>

#include "ssmc/drl/agent.hpp"
#include "ssmc/policy.hpp"

namespace ssmc::drl {

class AgentPolicy final : public Policy {
 public:
  // `keep_in_region`: the agent's AgentConfig::keep_in_region, so it plays as it was trained.
  AgentPolicy(Agent& agent, bool keep_in_region) : agent_(agent), keep_in_region_(keep_in_region) {}
  std::string name() const override { return agent_.algorithm(); }
  void begin_episode(const env::SsmcEnv&, std::uint64_t seed) override {
    agent_.begin_episode(seed, false);
  }
  std::vector<double> act(const env::SsmcEnv& env) override {
    const std::vector<double> action = agent_.act(env.observation(), false);
    return keep_in_region_ ? env.keep_in_region(action) : action;
  }

 private:
  Agent& agent_;
  bool keep_in_region_;
};

}  // namespace ssmc::drl
