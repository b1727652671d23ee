#include "ssmc/drl/factory.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "ssmc/drl/ddpg.hpp"
#include "ssmc/drl/ppo.hpp"
#include "ssmc/drl/sac.hpp"
#include "ssmc/drl/td3.hpp"
#include "ssmc/drl/transsac.hpp"

namespace ssmc::drl {

namespace {
// One line per algorithm: the paper's SAC and TransSAC, and the baselines DDPG, TD3 and PPO.
const std::vector<std::pair<std::string, AgentMaker>>& registry() {
  static const std::vector<std::pair<std::string, AgentMaker>> makers = {
      {"sac", &make_sac},       {"transsac", &make_transsac}, {"ddpg", &make_ddpg_agent},
      {"td3", &make_td3_agent}, {"ppo", &make_ppo_agent},
  };
  return makers;
}
}  // namespace

std::unique_ptr<Agent> make_agent(const AgentConfig& config, std::size_t observation_size,
                                  std::size_t action_size, std::size_t reward_size) {
  config.validate();
  for (const auto& [name, maker] : registry())
    if (name == config.algorithm) return maker(config, observation_size, action_size, reward_size);
  throw std::invalid_argument(fmt::format("unknown algorithm \"{}\": known are {}",
                                          config.algorithm, fmt::join(algorithm_names(), ", ")));
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

}  // namespace ssmc::drl
