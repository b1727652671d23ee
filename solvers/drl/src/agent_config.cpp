#include "ssmc/drl/agent_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/option_reader.hpp"

namespace ssmc::drl {

void AgentConfig::describe(FieldList& f) {
  f.text("algorithm", algorithm, "agent", {"sac", "transsac", "ddpg", "td3", "ppo"});
  f.integer("seed", seed, "seed of every random draw of the agent", 0);
  f.integer("hidden_width", hidden_width, "units per hidden layer", 1, 4096);
  f.integer("hidden_depth", hidden_depth, "hidden layers per network", 1, 16);
  f.positive("actor_learning_rate", actor_learning_rate, "Adam step of the actor", 1.0);
  f.positive("critic_learning_rate", critic_learning_rate, "Adam step of the critics", 1.0);
  f.integer("learning_rate_decay_steps", learning_rate_decay_steps,
            "environment steps over which the LRs fall linearly (0: constant)", 0);
  f.real("learning_rate_final_fraction", learning_rate_final_fraction,
         "LR at the end of the decay / initial LR", 0.0, 1.0);
  f.integer("batch_size", batch_size, "transitions per gradient step", 1);
  f.real("discount", discount, "gamma", 0.0, 1.0);
  f.positive("soft_update", soft_update, "kappa of the target networks", 1.0);
  f.flag("normalise_observations", normalise_observations, "running observation normalisation");
  f.integer("replay_capacity", replay_capacity, "replay buffer size", 1);
  f.integer("warmup_steps", warmup_steps, "random-action steps before learning", 0);
  f.integer("update_every", update_every, "environment steps between update rounds", 1);
  f.integer("gradient_steps", gradient_steps, "gradient steps per round", 1);
  f.positive("alpha", alpha, "entropy temperature (initial when alpha_auto)");
  f.flag("alpha_auto", alpha_auto, "tune alpha to the target entropy");
  f.flag("fused_heads", fused_heads,
         "SAC/TransSAC: gradients by hand-written BLAS passes (false: LibTorch autograd)");
  f.real("target_entropy_per_action", target_entropy_per_action, "target entropy / |A|");
  f.reals("weights", weights, "objective weights tau (empty: equal)", 0.0, 1.0);
  f.flag("weight_conditioned", weight_conditioned, "tau as network input, drawn per episode");
  f.flag("keep_in_region", keep_in_region, "ssmc: moves shortened to stay in the region");
  f.flag("energy_shaping", energy_shaping,
         "ssmc: kinetic and potential energy learned in discount-consistent form");
  f.flag("mab", mab, "MAB weight scheme (TransSAC)");
  f.reals("mab_arms", mab_arms, "tau_1 of each arm", 0.0, 1.0);
  f.real("mab_epsilon", mab_epsilon, "epsilon-greedy exploration", 0.0, 1.0);
  f.reals("mab_reference_weights", mab_reference_weights, "weights of the arm utility", 0.0, 1.0);
  f.integer("model_dim", model_dim, "transformer d_model", 1, 1024);
  f.integer("window", window, "tokens per window K", 1, 256);
  f.integer("heads", heads, "attention heads", 1, 64);
  f.integer("ff_expansion", ff_expansion, "feed-forward width / d_model", 1, 64);
  f.positive("positional_base", positional_base, "varpi of Eq. 25");
  f.real("ou_theta", ou_theta, "OU mean reversion", 0.0);
  f.real("ou_sigma", ou_sigma, "OU noise scale", 0.0);
  f.integer("policy_delay", policy_delay, "TD3 critic steps per actor step", 1);
  f.real("target_noise", target_noise, "TD3 target policy smoothing std", 0.0);
  f.real("target_noise_clip", target_noise_clip, "TD3 smoothing clip", 0.0);
  f.real("exploration_noise", exploration_noise, "Gaussian exploration std", 0.0);
  f.positive("ppo_clip", ppo_clip, "PPO ratio clip", 1.0);
  f.real("gae_lambda", gae_lambda, "GAE lambda", 0.0, 1.0);
  f.real("entropy_coefficient", entropy_coefficient, "PPO entropy bonus", 0.0);
  f.real("value_coefficient", value_coefficient, "PPO value loss weight", 0.0);
  f.positive("max_grad_norm", max_grad_norm, "gradient norm clip");
  f.integer("rollout_steps", rollout_steps, "PPO steps per rollout", 1);
  f.integer("ppo_epochs", ppo_epochs, "PPO epochs per rollout", 1);
  f.integer("minibatch_size", minibatch_size, "PPO minibatch", 1);
}

void AgentConfig::validate() const {
  AgentConfig copy = *this;
  check_ranges(copy, "agent");
  if (model_dim % heads != 0)
    throw std::invalid_argument(fmt::format(
        "agent.model_dim = {}: must be a multiple of agent.heads = {}", model_dim, heads));
  if (model_dim % 2 != 0)
    throw std::invalid_argument(
        fmt::format("agent.model_dim = {}: must be even (sine/cosine pairs, Eq. 25)", model_dim));
  if (!weights.empty()) check_weights(weights, "agent.weights");
  if (!mab_reference_weights.empty())
    check_weights(mab_reference_weights, "agent.mab_reference_weights");
  if (mab_arms.empty()) throw std::invalid_argument("agent.mab_arms: must name at least one arm");
}

std::vector<double> AgentConfig::resolved_weights(std::size_t reward_size) const {
  if (weights.empty()) return std::vector<double>(reward_size, 1.0 / double(reward_size));
  if (weights.size() != reward_size)
    throw std::invalid_argument(
        fmt::format("agent.weights has {} entries: the environment has {} objectives",
                    weights.size(), reward_size));
  return weights;
}

bool AgentConfig::uses_mab(std::size_t reward_size) const {
  return algorithm == "transsac" && mab && !weight_conditioned && reward_size == 2;
}

std::vector<double> AgentConfig::judging_weights(std::size_t reward_size) const {
  return uses_mab(reward_size) ? mab_reference_weights : resolved_weights(reward_size);
}

void set_parameter(AgentConfig& config, const std::string& key, const std::string& value) {
  FieldList fields;
  config.describe(fields);
  read_assignment(key + "=" + value, fields, "agent", "agent parameter");
}

void apply_override(AgentConfig& config, const std::string& assignment) {
  FieldList fields;
  config.describe(fields);
  read_assignment(assignment, fields, "agent", "--set");
}

nlohmann::json config_to_json(const AgentConfig& config) {
  AgentConfig copy = config;
  FieldList fields;
  copy.describe(fields);
  return fields_to_json(fields);
}

AgentConfig config_from_json(const nlohmann::json& json) {
  AgentConfig config;
  FieldList fields;
  config.describe(fields);
  read_fields(json, fields, "agent", "agent configuration");
  return config;
}

void apply_environment_defaults(AgentConfig& config, const std::string& environment) {
  if (environment == "pendulum") {
    config.discount = 0.99;
    config.actor_learning_rate = 1e-3;
    config.critic_learning_rate = 1e-3;
  }
  // On ssmc two gradient steps per environment step (the paper gives no update-to-data ratio):
  // at 50 000 steps, seed 1, it lifted SAC's evaluation return from -69.4 to -44.7 and TransSAC's
  // from -193 to -38 (docs/drl.md, "On the ssmc environment"); UTD 4 did no better than 2.
  if (environment == "ssmc") config.gradient_steps = 2;
}

void apply_scenario_defaults(AgentConfig& config, const Scenario& scenario) {
  config.discount = scenario.reward.discount;
  config.keep_in_region = true;
}

}  // namespace ssmc::drl
