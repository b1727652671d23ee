#pragma once
// Hyper-parameters of a deep-RL agent: the fields every algorithm reads, then one section per
// algorithm (algorithm_options.hpp), declared once so that the CLI, the checkpoint manifest and the
// docs read the same list. Defaults are the paper's (Section V-A and
// its hyper-parameter study: 2 hidden layers of 128 ReLU units, Adam, batch 128, LR 0.003,
// gamma 0.9, kappa 0.005, 8 heads, expansion 8, epsilon 0.1, varpi 10000) and, for the comparison
// algorithms, Table III's (OU noise 0.15/0.2, TD3 delay 2 and target noise 0.2 clipped at 0.5, PPO
// clip 0.2, GAE lambda 0.9, entropy coefficient 0.01). Values the paper leaves open carry the
// source of their default beside them.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssmc/drl/algorithm_options.hpp"
#include "ssmc/parameter_table.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::drl {

struct AgentConfig {
  std::string algorithm = "sac";  // sac, transsac, ddpg, td3, ppo
  std::int64_t seed = 1;

  // Networks (paper Section V-A).
  std::int64_t hidden_width = 128;
  std::int64_t hidden_depth = 2;
  double actor_learning_rate = 3e-3;   // paper's best LR (Fig. 5a)
  double critic_learning_rate = 3e-3;  // same LR for every network, as the paper reports one
  // Linear decay of both learning rates to learning_rate_final_fraction of their value over the
  // first learning_rate_decay_steps environment steps (learning_rate_schedule.hpp); 0 = constant,
  // the paper's schedule (decay over 50 000 steps did not measurably help on ssmc, docs/drl.md).
  std::int64_t learning_rate_decay_steps = 0;
  double learning_rate_final_fraction = 0.1;
  std::int64_t batch_size = 128;
  double discount =
      0.9;  // gamma, the paper's; ssmc: the scenario's [reward] discount, Pendulum 0.99
  double soft_update = 0.005;  // kappa, Table II
  bool normalise_observations =
      true;  // running mean/variance (Welford), see observation_normaliser.hpp

  // Off-policy schedule (Haarnoja et al. 2018 / SpinningUp defaults where the paper is silent).
  std::int64_t replay_capacity = 1000000;
  std::int64_t warmup_steps = 1000;  // uniform random actions before the first update
  std::int64_t update_every = 1;     // environment steps between update rounds
  std::int64_t gradient_steps = 1;   // gradient steps per round (update-to-data ratio 1)

  // Objective weights tau (Eq. 19). Empty means equal weights 1/m.
  std::vector<double> weights;
  // Weight-conditioned option: tau is an input of actor and critics, drawn per episode (and per
  // sampled transition in updates) uniformly on the simplex; one run then serves every weight.
  bool weight_conditioned = false;

  // ssmc only: every move is shortened to end inside the flight region (C1-C3) before it reaches
  // the environment (SsmcEnv::keep_in_region), as the scripted policies do with theirs, so the
  // region penalty k[t] = 0 never fires. On for ssmc (apply_scenario_defaults): learning the region
  // from that penalty cost SAC 9-17 in return at 50 000 steps (seed 1, docs/drl.md). The replay
  // keeps the agent's own action; the projection is part of the environment it learns.
  bool keep_in_region = false;
  // ssmc only: the UAV's kinetic and potential energy terms of Eq. 11 telescope over an episode,
  // but under a discount gamma < 1 they read as a cost of (1 - gamma) Phi per slot for flying
  // high or fast (Phi = 1/2 m v^2 + m g (z - z_min); at z_max and gamma 0.95, 0.115 in energy
  // reward per slot). With this option the agent learns from their discount-consistent form
  // gamma Phi(s') - Phi(s) (potential-based shaping, Ng et al. 1999), while returns, evaluations
  // and the MAB keep the MDP's reward. Off: it did not measurably help SAC (docs/drl.md).
  bool energy_shaping = false;

  // TransSAC chooses its weights with the MAB weight scheme (Algorithm 3, docs/model.md) when
  // true; its parameters are the `bandit` section. A top-level switch, as studies turn it off
  // for the fixed-weight ablation (comparison.toml).
  bool mab = true;

  // Each algorithm's own parameters, one section each (agent.td3.policy_delay, --set
  // ppo.clip=0.1), as pagmo's algorithms take their own typed parameters: a field of one
  // algorithm cannot be mistaken for another's, and the docs list them by algorithm.
  SacOptions sac;
  MabOptions bandit;
  TransSacOptions transsac;
  DdpgOptions ddpg;
  Td3Options td3;
  PpoOptions ppo;

  void describe(FieldList& fields);
  // Throws std::invalid_argument naming the field, the value and the rule.
  void validate() const;
  // The weights for reward_size objectives: `weights` if given (size checked), else 1/m each.
  std::vector<double> resolved_weights(std::size_t reward_size) const;
  // Whether the agent chooses its weights with the MAB: TransSAC with `mab`, two objectives and
  // no weight conditioning.
  bool uses_mab(std::size_t reward_size) const;
  // The weights a fixed-weight agent is judged by: the MAB's reference weights when it uses the
  // MAB, else its own.
  std::vector<double> judging_weights(std::size_t reward_size) const;
};

// The field `key` from its text, through the one option reader (ssmc/option_reader.hpp): the
// value in TOML syntax, a bare word as text. Throws ssmc::ScenarioError (a std::invalid_argument)
// naming the key, the value and the rule, for an unknown key, a wrong type or a value out of range.
void set_parameter(AgentConfig& config, const std::string& key, const std::string& value);
// A "key=value" override (the CLI's --set): "--set: agent.batch_size = 0: must be >= 1".
void apply_override(AgentConfig& config, const std::string& assignment);
// The section key a format-1 (flat) field now has ("policy_delay" -> "td3.policy_delay"); empty
// for a key that was not renamed.
std::string legacy_agent_key(std::string_view key);

// Every field by its key, sections as nested objects, and back (checkpoints and trainer.json
// record the configuration so `ssmc evaluate` can rebuild the agent), through the same reader:
// unknown keys, wrong types and values out of range throw. The JSON carries "format":
// kAgentConfigFormat. Format 1 (no "format" key: every field at the top level, before the
// per-algorithm sections) still loads, its keys renamed as legacy_agent_key says; a later format
// is refused naming it.
inline constexpr int kAgentConfigFormat = 2;
nlohmann::json config_to_json(const AgentConfig& config);
AgentConfig config_from_json(const nlohmann::json& json);

// Environment-specific defaults applied before user overrides: on "pendulum" the discount of the
// Gymnasium benchmark's standard settings (gamma 0.99, SpinningUp / Stable-Baselines3 zoo) and
// LR 1e-3; on "ssmc" the paper's values stay, with two gradient steps per environment step.
void apply_environment_defaults(AgentConfig& config, const std::string& environment);

// Defaults an ssmc scenario sets, applied after apply_environment_defaults and before user
// overrides: the MDP's discount ([reward] discount, gamma of Eq. 19) and keep_in_region.
void apply_scenario_defaults(AgentConfig& config, const Scenario& scenario);

}  // namespace ssmc::drl
