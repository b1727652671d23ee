#pragma once
// TD3 (Fujimoto, van Hoof, Meger 2018) with the settings of the paper's Table III: batch 128,
// kappa = 0.005, gamma = 0.9, learning rate 3e-4, policy delay 2, target policy noise 0.2 clipped
// at 0.5; Gaussian exploration noise 0.1 (Fujimoto et al.) and uniform warm-up actions.
//
// Vector reward: both critics have one output per objective, as SAC's (sac.hpp) and DDPG's. The
// clipped double-Q target takes, sample by sample, the whole vector of the critic whose scalarised
// value tau . Q'_k is smaller (twin_min_target), so for one objective it is exactly min(Q'_1, Q'_2)
// and for several it stays the pessimistic choice under the weight the policy optimises.
#include <cstddef>
#include <memory>

#include <torch/torch.h>

#include "ssmc/drl/agent.hpp"
#include "ssmc/drl/agent_config.hpp"

namespace ssmc::drl {

// Target policy smoothing (Fujimoto et al. 2018, Eq. 14):
// clip(target_action + clip(noise_std * standard_normal, -noise_clip, noise_clip), -1, 1).
torch::Tensor smoothed_target_action(const torch::Tensor& target_action,
                                     const torch::Tensor& standard_normal, double noise_std,
                                     double noise_clip);

// q1, q2: [B, M]; weights: [M]. Row b of the result is q1[b] where tau . q1[b] <= tau . q2[b],
// else q2[b].
torch::Tensor twin_min_target(const torch::Tensor& q1, const torch::Tensor& q2,
                              const torch::Tensor& weights);

std::unique_ptr<Agent> make_td3_agent(const AgentConfig& config, std::size_t observation_size,
                                      std::size_t action_size, std::size_t reward_size);

}  // namespace ssmc::drl
