#include "ssmc/drl/agent_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/option_reader.hpp"

namespace ssmc::drl {

void SacOptions::describe(FieldList& f) {
  f.positive("alpha", alpha, "entropy temperature (initial when alpha_auto)");
  f.flag("alpha_auto", alpha_auto, "tune alpha to the target entropy");
  f.real("target_entropy_per_action", target_entropy_per_action, "target entropy / |A|");
  f.flag("fused_heads", fused_heads,
         "gradients by hand-written BLAS passes (false: LibTorch autograd)");
}

void MabOptions::describe(FieldList& f) {
  f.reals("arms", arms, "tau_1 of each arm", 0.0, 1.0);
  f.real("epsilon", epsilon, "epsilon-greedy exploration", 0.0, 1.0);
  f.reals("reference_weights", reference_weights, "weights of the arm utility", 0.0, 1.0);
}

void TransSacOptions::describe(FieldList& f) {
  f.integer("model_dim", model_dim, "transformer d_model", 1, 1024);
  f.integer("window", window, "tokens per window K", 1, 256);
  f.integer("heads", heads, "attention heads", 1, 64);
  f.integer("ff_expansion", ff_expansion, "feed-forward width / d_model", 1, 64);
  f.positive("positional_base", positional_base, "varpi of Eq. 25");
}

void DdpgOptions::describe(FieldList& f) {
  f.real("ou_theta", ou_theta, "OU mean reversion", 0.0);
  f.real("ou_sigma", ou_sigma, "OU noise scale", 0.0);
}

void Td3Options::describe(FieldList& f) {
  f.integer("policy_delay", policy_delay, "critic steps per actor step", 1);
  f.real("target_noise", target_noise, "target policy smoothing std", 0.0);
  f.real("target_noise_clip", target_noise_clip, "smoothing clip", 0.0);
  f.real("exploration_noise", exploration_noise, "Gaussian exploration std", 0.0);
}

void PpoOptions::describe(FieldList& f) {
  f.positive("clip", clip, "ratio clip", 1.0);
  f.real("gae_lambda", gae_lambda, "GAE lambda", 0.0, 1.0);
  f.real("entropy_coefficient", entropy_coefficient, "entropy bonus", 0.0);
  f.real("value_coefficient", value_coefficient, "value loss weight", 0.0);
  f.positive("max_grad_norm", max_grad_norm, "gradient norm clip");
  f.integer("rollout_steps", rollout_steps, "steps per rollout", 1);
  f.integer("epochs", epochs, "epochs per rollout", 1);
  f.integer("minibatch_size", minibatch_size, "minibatch", 1);
}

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
  f.reals("weights", weights, "objective weights tau (empty: equal)", 0.0, 1.0);
  f.flag("weight_conditioned", weight_conditioned, "tau as network input, drawn per episode");
  f.flag("keep_in_region", keep_in_region, "ssmc: moves shortened to stay in the region");
  f.flag("energy_shaping", energy_shaping,
         "ssmc: kinetic and potential energy learned in discount-consistent form");
  f.flag("mab", mab, "TransSAC: weights chosen by the MAB scheme (the `bandit` section)");
  f.section("sac", sac, "SAC and TransSAC");
  f.section("bandit", bandit, "TransSAC's MAB weight scheme (Algorithm 3)");
  f.section("transsac", transsac, "TransSAC's encoder (Eqs. 25-28)");
  f.section("ddpg", ddpg, "DDPG's exploration (Table III)");
  f.section("td3", td3, "TD3 (Table III, Fujimoto et al. 2018)");
  f.section("ppo", ppo, "PPO (Table III, Schulman et al. 2017)");
}

void AgentConfig::validate() const {
  AgentConfig copy = *this;
  check_ranges(copy, "agent");
  if (transsac.model_dim % transsac.heads != 0)
    throw std::invalid_argument(fmt::format(
        "agent.transsac.model_dim = {}: must be a multiple of agent.transsac.heads = {}",
        transsac.model_dim, transsac.heads));
  if (transsac.model_dim % 2 != 0)
    throw std::invalid_argument(
        fmt::format("agent.transsac.model_dim = {}: must be even (sine/cosine pairs, Eq. 25)",
                    transsac.model_dim));
  if (!weights.empty()) check_weights(weights, "agent.weights");
  if (!bandit.reference_weights.empty())
    check_weights(bandit.reference_weights, "agent.bandit.reference_weights");
  if (bandit.arms.empty())
    throw std::invalid_argument("agent.bandit.arms: must name at least one arm");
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
  return uses_mab(reward_size) ? bandit.reference_weights : resolved_weights(reward_size);
}

namespace {

// Format 1 kept every field at the top level; these moved into their algorithm's section.
constexpr std::pair<std::string_view, std::string_view> kLegacyKeys[] = {
    {"alpha", "sac.alpha"},
    {"alpha_auto", "sac.alpha_auto"},
    {"target_entropy_per_action", "sac.target_entropy_per_action"},
    {"fused_heads", "sac.fused_heads"},
    {"mab_arms", "bandit.arms"},
    {"mab_epsilon", "bandit.epsilon"},
    {"mab_reference_weights", "bandit.reference_weights"},
    {"model_dim", "transsac.model_dim"},
    {"window", "transsac.window"},
    {"heads", "transsac.heads"},
    {"ff_expansion", "transsac.ff_expansion"},
    {"positional_base", "transsac.positional_base"},
    {"ou_theta", "ddpg.ou_theta"},
    {"ou_sigma", "ddpg.ou_sigma"},
    {"policy_delay", "td3.policy_delay"},
    {"target_noise", "td3.target_noise"},
    {"target_noise_clip", "td3.target_noise_clip"},
    {"exploration_noise", "td3.exploration_noise"},
    {"ppo_clip", "ppo.clip"},
    {"gae_lambda", "ppo.gae_lambda"},
    {"entropy_coefficient", "ppo.entropy_coefficient"},
    {"value_coefficient", "ppo.value_coefficient"},
    {"max_grad_norm", "ppo.max_grad_norm"},
    {"rollout_steps", "ppo.rollout_steps"},
    {"ppo_epochs", "ppo.epochs"},
    {"minibatch_size", "ppo.minibatch_size"},
};

// A key of format 1 given where format 2 is read (--set, a study's agent table): one message
// that names the new key, rather than the reader's list of known keys.
void refuse_legacy_key(std::string_view assignment, const std::string& source) {
  const std::string_view key = assignment.substr(0, assignment.find('='));
  const auto first = key.find_first_not_of(" \t");
  const auto last = key.find_last_not_of(" \t");
  if (first == std::string_view::npos) return;
  const std::string_view trimmed = key.substr(first, last - first + 1);
  if (const std::string renamed = legacy_agent_key(trimmed); !renamed.empty())
    throw ScenarioError(fmt::format("{}: agent.{}: renamed agent.{} (options by algorithm)", source,
                                    trimmed, renamed));
}

}  // namespace

std::string legacy_agent_key(std::string_view key) {
  for (const auto& [old_key, new_key] : kLegacyKeys)
    if (old_key == key) return std::string(new_key);
  return {};
}

void set_parameter(AgentConfig& config, const std::string& key, const std::string& value) {
  refuse_legacy_key(key, "agent parameter");
  FieldList fields;
  config.describe(fields);
  read_assignment(key + "=" + value, fields, "agent", "agent parameter");
}

void apply_override(AgentConfig& config, const std::string& assignment) {
  refuse_legacy_key(assignment, "--set");
  FieldList fields;
  config.describe(fields);
  read_assignment(assignment, fields, "agent", "--set");
}

nlohmann::json config_to_json(const AgentConfig& config) {
  AgentConfig copy = config;
  FieldList fields;
  copy.describe(fields);
  nlohmann::json json = fields_to_json(fields);
  json["format"] = kAgentConfigFormat;
  return json;
}

AgentConfig config_from_json(const nlohmann::json& json) {
  const std::string source = "agent configuration";
  if (!json.is_object())
    throw ScenarioError(fmt::format("{}: expected an object, got {}", source, json.type_name()));
  nlohmann::json fields_json = json;
  int format = 1;
  if (const auto it = fields_json.find("format"); it != fields_json.end()) {
    if (!it->is_number_integer())
      throw ScenarioError(fmt::format("{}: format = {}: expected an integer", source, it->dump()));
    format = it->get<int>();
    fields_json.erase(it);
  }
  if (format < 1 || format > kAgentConfigFormat)
    throw ScenarioError(
        fmt::format("{}: format {}: this build reads formats 1 to {} (a newer ssmc wrote it)",
                    source, format, kAgentConfigFormat));
  if (format == 1) {
    for (const auto& [old_key, new_key] : kLegacyKeys) {
      const auto it = fields_json.find(std::string(old_key));
      if (it == fields_json.end()) continue;
      const auto dot = new_key.find('.');
      fields_json[std::string(new_key.substr(0, dot))][std::string(new_key.substr(dot + 1))] = *it;
      fields_json.erase(std::string(old_key));
    }
  }
  AgentConfig config;
  FieldList fields;
  config.describe(fields);
  read_fields(fields_json, fields, "agent", source);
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
