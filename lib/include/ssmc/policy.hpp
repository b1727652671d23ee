#pragma once
// What acts in an episode: one action per slot from the environment as it is (the scripted
// baselines of policies.hpp, a replayed decision vector of replay.hpp, a trained agent).
#include <cstdint>
#include <string>
#include <vector>

#include "ssmc/env/ssmc_env.hpp"

namespace ssmc {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  virtual void begin_episode(const env::SsmcEnv& env, std::uint64_t seed) = 0;
  virtual std::vector<double> act(const env::SsmcEnv& env) = 0;
};

}  // namespace ssmc
