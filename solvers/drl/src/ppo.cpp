#include "ssmc/drl/ppo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "ssmc/drl/checkpoint.hpp"
#include "ssmc/drl/gae.hpp"
#include "ssmc/drl/learning_rate_schedule.hpp"
#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/observation_normaliser.hpp"
#include "ssmc/drl/rollout_buffer.hpp"
#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/drl/vector_critic.hpp"
#include "ssmc/random.hpp"

namespace ssmc::drl {
namespace {

std::vector<double> to_doubles(const torch::Tensor& t) {
  const auto c = t.to(torch::kFloat64).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

class PpoAgent final : public Agent {
 public:
  PpoAgent(const AgentConfig& config, std::size_t observation_size, std::size_t action_size,
           std::size_t reward_size)
      : config_(config),
        observation_size_(observation_size),
        action_size_(action_size),
        reward_size_(reward_size),
        weights_(config.resolved_weights(reward_size)),
        normaliser_(observation_size, config.normalise_observations),
        rollout_(static_cast<std::size_t>(config.ppo.rollout_steps), observation_size, action_size,
                 reward_size),
        action_rng_(static_cast<std::uint64_t>(config.seed), "ppo_action"),
        minibatch_rng_(static_cast<std::uint64_t>(config.seed), "ppo_minibatch") {
    if (config.ppo.minibatch_size > config.ppo.rollout_steps)
      throw std::invalid_argument(
          fmt::format("ppo: minibatch_size = {} must not exceed rollout_steps = {}",
                      config.ppo.minibatch_size, config.ppo.rollout_steps));
    torch::manual_seed(derive_seed(static_cast<std::uint64_t>(config.seed), "ppo_init"));
    const auto obs = static_cast<std::int64_t>(observation_size);
    const auto act = static_cast<std::int64_t>(action_size);
    const auto hidden = hidden_sizes(config.hidden_width, config.hidden_depth);
    // Small initial policy outputs (as Andrychowicz et al. 2021 recommend for PPO, 0.01 scale).
    policy_ = Mlp(MlpOptions{obs, hidden, act, 1e-2});
    value_ = VectorCritic(obs, hidden, static_cast<std::int64_t>(reward_size));
    log_std_ = torch::zeros({act}, torch::kFloat32).set_requires_grad(true);
    std::vector<torch::optim::OptimizerParamGroup> groups;
    auto policy_parameters = policy_->parameters();
    policy_parameters.push_back(log_std_);
    groups.emplace_back(policy_parameters,
                        std::make_unique<torch::optim::AdamOptions>(config.actor_learning_rate));
    groups.emplace_back(value_->parameters(),
                        std::make_unique<torch::optim::AdamOptions>(config.critic_learning_rate));
    optimizer_ = std::make_unique<torch::optim::Adam>(
        std::move(groups), torch::optim::AdamOptions(config.actor_learning_rate));
    refresh_weights();
  }

  std::string algorithm() const override { return "ppo"; }

  void begin_episode(std::uint64_t, bool) override { pending_.reset(); }

  std::vector<double> act(std::span<const double> observation, bool explore) override {
    if (observation.size() != observation_size_)
      throw std::invalid_argument(fmt::format("ppo: observation has {} entries, expected {}",
                                              observation.size(), observation_size_));
    const auto normalised = normaliser_.normalise(observation);
    torch::NoGradGuard no_grad;
    const auto mean =
        policy_->forward(torch::tensor(normalised, torch::kFloat32)
                             .reshape({1, static_cast<std::int64_t>(observation_size_)}));
    const auto mean_a = mean.accessor<float, 2>();
    const auto log_std_a = log_std_.accessor<float, 1>();
    std::vector<double> action(action_size_);
    Pending pending{std::vector<double>(observation.begin(), observation.end()),
                    std::vector<double>(action_size_),
                    std::vector<double>(normalised.begin(), normalised.end())};
    for (std::size_t i = 0; i < action_size_; ++i) {
      const auto k = static_cast<std::int64_t>(i);
      double u = mean_a[0][k];
      if (explore) u += std::exp(static_cast<double>(log_std_a[k])) * action_rng_.normal();
      pending.raw_action[i] = u;
      action[i] = std::clamp(u, -1.0, 1.0);
    }
    if (explore) pending_ = std::move(pending);
    return action;
  }

  void observe(const Transition& transition) override {
    if (!pending_ || pending_->observation != transition.observation)
      throw std::logic_error(
          "ppo: observe() needs the transition of the last act(observation, explore = true)");
    // Stored normalised with the statistics the action was chosen under, so the old
    // log-probabilities of the update are those of the behaviour policy.
    const auto next = normaliser_.normalise(transition.next_observation);
    rollout_.add(pending_->normalised, pending_->raw_action, transition.reward,
                 std::vector<double>(next.begin(), next.end()), transition.terminated,
                 transition.terminated || transition.truncated);
    normaliser_.update(transition.observation);
    pending_.reset();
  }

  void end_episode(std::span<const double>) override { pending_.reset(); }

  UpdateStats maybe_update(std::uint64_t env_step) override {
    UpdateStats stats;
    if (!rollout_.full()) return stats;
    const std::array<double, 2> initial = {config_.actor_learning_rate,
                                           config_.critic_learning_rate};
    apply_learning_rate_schedule(*optimizer_, initial, env_step, config_);
    update(stats);
    rollout_.clear();
    return stats;
  }

  std::vector<double> weights() const override { return weights_; }

  void set_weights(std::span<const double> weights) override {
    weights_ = agent_weights(weights, reward_size_, algorithm());
    refresh_weights();
  }

  void save(const std::filesystem::path& dir) const override {
    // A writer only reads the members.
    save_members(dir, algorithm(),
                 [this](CheckpointMembers& m) { const_cast<PpoAgent&>(*this).members(m); });
  }

  void load(const std::filesystem::path& dir) override {
    load_members(dir, algorithm(), [this](CheckpointMembers& m) { members(m); });
    refresh_weights();
    pending_.reset();
  }

 private:
  // Every checkpointed member, once: save() walks it with a writer, load() with a reader.
  void members(CheckpointMembers& m) {
    m.fixed("observation_size", observation_size_);
    m.fixed("action_size", action_size_);
    m.fixed("reward_size", reward_size_);
    m.fixed("hidden_width", config_.hidden_width);
    m.fixed("hidden_depth", config_.hidden_depth);
    m.fixed("rollout_steps", config_.ppo.rollout_steps);
    m.value("weights", weights_);
    m.value("gradient_steps", gradient_steps_);
    m.module("policy", *policy_);
    m.module("value", *value_);
    m.tensor("log_std", log_std_);
    m.optimizer("optimizer", *optimizer_);
    m.blob("rollout", rollout_);
    m.blob("normaliser", normaliser_);
    m.rng("action_rng", action_rng_);
    m.rng("minibatch_rng", minibatch_rng_);
  }

  struct Pending {
    std::vector<double> observation, raw_action, normalised;
  };

  void refresh_weights() {
    weights_tensor_ =
        torch::tensor(std::vector<float>(weights_.begin(), weights_.end()), torch::kFloat32);
  }

  void update(UpdateStats& stats) {
    const auto steps = static_cast<std::int64_t>(rollout_.size());
    const auto observations = rollout_.observations();
    const auto actions = rollout_.raw_actions();
    torch::Tensor old_log_prob, advantages, returns;
    {
      torch::NoGradGuard no_grad;
      old_log_prob = gaussian_log_prob(actions, policy_->forward(observations), log_std_);
      const auto values = to_doubles(value_->forward({observations}));
      const auto next_values = to_doubles(value_->forward({rollout_.next_observations()}));
      const auto gae = generalised_advantages(
          rollout_.rewards(), values, next_values, rollout_.terminated(), rollout_.episode_end(),
          reward_size_, config_.discount, config_.ppo.gae_lambda);
      const auto m = static_cast<std::int64_t>(reward_size_);
      const auto vector_advantage =
          torch::tensor(gae.advantages, torch::kFloat64).reshape({steps, m}).to(torch::kFloat32);
      returns = torch::tensor(gae.returns, torch::kFloat64).reshape({steps, m}).to(torch::kFloat32);
      advantages = scalarise(vector_advantage, weights_tensor_);
      advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8);
    }
    const auto batch = config_.ppo.minibatch_size;
    double policy_sum = 0.0, value_sum = 0.0, entropy_sum = 0.0;
    std::vector<std::int64_t> order(static_cast<std::size_t>(steps));
    for (std::int64_t epoch = 0; epoch < config_.ppo.epochs; ++epoch) {
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int64_t>(i);
      for (std::size_t i = order.size(); i > 1; --i)  // Fisher-Yates with the seeded stream
        std::swap(order[i - 1], order[minibatch_rng_.below(i)]);
      for (std::int64_t start = 0; start + batch <= steps; start += batch) {
        const auto index = torch::tensor(
            std::vector<std::int64_t>(order.begin() + start, order.begin() + start + batch),
            torch::kInt64);
        const auto obs = observations.index_select(0, index);
        const auto log_prob =
            gaussian_log_prob(actions.index_select(0, index), policy_->forward(obs), log_std_);
        const auto policy_loss =
            ppo_clipped_loss(log_prob, old_log_prob.index_select(0, index),
                             advantages.index_select(0, index), config_.ppo.clip);
        const auto value_loss =
            (value_->forward({obs}) - returns.index_select(0, index)).pow(2).sum(-1).mean();
        // Entropy of a diagonal Gaussian: sum_i (log_std_i + 0.5 log(2 pi e)).
        const auto entropy =
            (log_std_ + 0.5 * std::log(2.0 * std::numbers::pi * std::numbers::e)).sum();
        const auto loss = policy_loss + config_.ppo.value_coefficient * value_loss -
                          config_.ppo.entropy_coefficient * entropy;
        optimizer_->zero_grad();
        loss.backward();
        if (config_.ppo.max_grad_norm > 0.0) {
          std::vector<torch::Tensor> parameters = policy_->parameters();
          parameters.push_back(log_std_);
          for (const auto& p : value_->parameters()) parameters.push_back(p);
          torch::nn::utils::clip_grad_norm_(parameters, config_.ppo.max_grad_norm);
        }
        optimizer_->step();
        policy_sum += policy_loss.item<double>();
        value_sum += value_loss.item<double>();
        entropy_sum += entropy.item<double>();
        ++stats.gradient_steps;
        ++gradient_steps_;
      }
    }
    if (stats.gradient_steps > 0) {
      const auto n = static_cast<double>(stats.gradient_steps);
      stats.losses["actor"] = policy_sum / n;
      stats.losses["value"] = value_sum / n;
      stats.losses["entropy"] = entropy_sum / n;
    }
  }

  AgentConfig config_;
  std::size_t observation_size_, action_size_, reward_size_;
  std::vector<double> weights_;
  torch::Tensor weights_tensor_;
  ObservationNormaliser normaliser_;
  RolloutBuffer rollout_;
  Rng action_rng_, minibatch_rng_;
  Mlp policy_{nullptr};
  VectorCritic value_{nullptr};
  torch::Tensor log_std_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::optional<Pending> pending_;
  std::uint64_t gradient_steps_ = 0;
};

}  // namespace

torch::Tensor ppo_clipped_loss(const torch::Tensor& log_prob, const torch::Tensor& old_log_prob,
                               const torch::Tensor& advantage, double clip) {
  const auto ratio = torch::exp(log_prob - old_log_prob);
  const auto unclipped = ratio * advantage;
  const auto clipped = ratio.clamp(1.0 - clip, 1.0 + clip) * advantage;
  return -torch::min(unclipped, clipped).mean();
}

torch::Tensor gaussian_log_prob(const torch::Tensor& sample, const torch::Tensor& mean,
                                const torch::Tensor& log_std) {
  const auto z = (sample - mean) * torch::exp(-log_std);
  return (-0.5 * z.pow(2) - log_std - 0.5 * std::log(2.0 * std::numbers::pi)).sum(-1, true);
}

std::unique_ptr<Agent> make_ppo_agent(const AgentConfig& config, std::size_t observation_size,
                                      std::size_t action_size, std::size_t reward_size) {
  return std::make_unique<PpoAgent>(config, observation_size, action_size, reward_size);
}

}  // namespace ssmc::drl
