#pragma once
// Linear learning-rate decay (agent options learning_rate_decay_steps and
// learning_rate_final_fraction): over the first `decay_steps` environment steps every Adam step
// falls linearly from its configured value to `final_fraction` of it, and stays there. With
// decay_steps = 0 the rate is constant. The schedule is a function of the environment step count
// alone, so a resumed run continues it where it stopped.
#include <cstdint>
#include <span>

#include <torch/torch.h>

#include "ssmc/drl/agent_config.hpp"

namespace ssmc::drl {

// initial * (1 - (1 - final_fraction) * min(1, env_steps / decay_steps)); `initial` when
// decay_steps is 0. final_fraction must lie in [0, 1] (std::invalid_argument).
double scheduled_learning_rate(double initial, std::uint64_t env_steps, std::int64_t decay_steps,
                               double final_fraction);
// Sets the step of parameter group g of an Adam optimiser to learning_rates[g]
// (std::invalid_argument for another optimiser or another number of groups).
void set_learning_rates(torch::optim::Optimizer& optimizer, std::span<const double> learning_rates);
// Every group g to scheduled_learning_rate(initial[g], env_steps, decay_steps, final_fraction).
void apply_learning_rate_schedule(torch::optim::Optimizer& optimizer,
                                  std::span<const double> initial, std::uint64_t env_steps,
                                  std::int64_t decay_steps, double final_fraction);
// The same with the agent's learning_rate_decay_steps and learning_rate_final_fraction.
void apply_learning_rate_schedule(torch::optim::Optimizer& optimizer,
                                  std::span<const double> initial, std::uint64_t env_steps,
                                  const AgentConfig& config);
// An actor optimiser from actor_learning_rate and a critic optimiser from critic_learning_rate,
// one parameter group each (SAC, TransSAC, TD3, DDPG).
void apply_learning_rate_schedule(torch::optim::Optimizer& actor, torch::optim::Optimizer& critic,
                                  std::uint64_t env_steps, const AgentConfig& config);

}  // namespace ssmc::drl
