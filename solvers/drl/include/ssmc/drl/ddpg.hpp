#pragma once
// DDPG (Lillicrap et al. 2016) with the settings of the paper's Table III: batch 128, soft target
// update kappa = 0.005, gamma = 0.9, learning rate 3e-4 (AgentConfig, Table III),
// Ornstein-Uhlenbeck exploration noise theta = 0.15, sigma = 0.2 (ou_noise.hpp).
//
// Vector reward: like SAC's (sac.hpp) the critic has one output per objective (vector_critic.hpp),
// trained on the per-objective Bellman targets y_m = r_m + gamma (1 - d) Q'_m(s', mu'(s')); the
// scalarisation weight tau enters only the actor loss, -mean(sum_m tau_m Q_m(s, mu(s))) (Eq. 19).
// For one objective this is the textbook DDPG.
//
// Actor: observation -> tanh(Mlp) in [-1, 1]^n, last layer initialised in +-3e-3 (Lillicrap et
// al.). Exploration: clip(mu(s) + x_OU, -1, 1) with the noise reset at every episode start; the
// first warmup_steps training actions are uniform on [-1, 1]^n (as SpinningUp's start_steps).
//
// Implemented in td3.cpp as TD3 with one critic, no policy delay and no target smoothing.
#include <cstddef>
#include <memory>

#include <torch/torch.h>

#include "ssmc/drl/agent.hpp"
#include "ssmc/drl/agent_config.hpp"

namespace ssmc::drl {

std::unique_ptr<Agent> make_ddpg_agent(const AgentConfig& config, std::size_t observation_size,
                                       std::size_t action_size, std::size_t reward_size);

}  // namespace ssmc::drl
