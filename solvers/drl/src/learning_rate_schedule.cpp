#include "ssmc/drl/learning_rate_schedule.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>
#include <vector>

namespace ssmc::drl {

double scheduled_learning_rate(double initial, std::uint64_t env_steps, std::int64_t decay_steps,
                               double final_fraction) {
  if (!(final_fraction >= 0.0 && final_fraction <= 1.0))
    throw std::invalid_argument(
        fmt::format("learning_rate_final_fraction = {}: must lie in [0, 1]", final_fraction));
  if (decay_steps < 0)
    throw std::invalid_argument(
        fmt::format("learning_rate_decay_steps = {}: must be >= 0", decay_steps));
  if (decay_steps == 0) return initial;
  const double progress = std::min(1.0, double(env_steps) / double(decay_steps));
  return initial * (1.0 - (1.0 - final_fraction) * progress);
}

void set_learning_rates(torch::optim::Optimizer& optimizer,
                        std::span<const double> learning_rates) {
  auto& groups = optimizer.param_groups();
  if (groups.size() != learning_rates.size())
    throw std::invalid_argument(fmt::format("set_learning_rates: {} rates for {} parameter groups",
                                            learning_rates.size(), groups.size()));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    auto* adam = dynamic_cast<torch::optim::AdamOptions*>(&groups[g].options());
    if (adam == nullptr)
      throw std::invalid_argument("set_learning_rates: the optimiser is not Adam");
    adam->lr(learning_rates[g]);
  }
}

void apply_learning_rate_schedule(torch::optim::Optimizer& optimizer,
                                  std::span<const double> initial, std::uint64_t env_steps,
                                  std::int64_t decay_steps, double final_fraction) {
  std::vector<double> rates;
  rates.reserve(initial.size());
  for (double lr : initial)
    rates.push_back(scheduled_learning_rate(lr, env_steps, decay_steps, final_fraction));
  set_learning_rates(optimizer, rates);
}

void apply_learning_rate_schedule(torch::optim::Optimizer& optimizer,
                                  std::span<const double> initial, std::uint64_t env_steps,
                                  const AgentConfig& config) {
  apply_learning_rate_schedule(optimizer, initial, env_steps, config.learning_rate_decay_steps,
                               config.learning_rate_final_fraction);
}

void apply_learning_rate_schedule(torch::optim::Optimizer& actor, torch::optim::Optimizer& critic,
                                  std::uint64_t env_steps, const AgentConfig& config) {
  apply_learning_rate_schedule(actor, {&config.actor_learning_rate, 1}, env_steps, config);
  apply_learning_rate_schedule(critic, {&config.critic_learning_rate, 1}, env_steps, config);
}

}  // namespace ssmc::drl
