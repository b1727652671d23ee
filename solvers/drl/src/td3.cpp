#include "ssmc/drl/td3.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ssmc/drl/checkpoint.hpp"
#include "ssmc/drl/detail/off_policy_updates.hpp"
#include "ssmc/drl/flat_parameters.hpp"
#include "ssmc/drl/learning_rate_schedule.hpp"
#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/observation_normaliser.hpp"
#include "ssmc/drl/replay_buffer.hpp"
#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/drl/soft_update.hpp"
#include "ssmc/drl/vector_critic.hpp"
#include "ssmc/random.hpp"

namespace ssmc::drl {
namespace {

torch::Tensor row_tensor(const std::vector<float>& values) {
  return torch::tensor(values, torch::kFloat32)
      .reshape({1, static_cast<std::int64_t>(values.size())});
}

class Td3Agent final : public Agent {
 public:
  Td3Agent(const AgentConfig& config, std::size_t observation_size, std::size_t action_size,
           std::size_t reward_size)
      : config_(config),
        observation_size_(observation_size),
        action_size_(action_size),
        reward_size_(reward_size),
        weights_(config.resolved_weights(reward_size)),
        normaliser_(observation_size, config.normalise_observations),
        buffer_(static_cast<std::size_t>(config.replay_capacity), observation_size, action_size,
                reward_size),
        replay_rng_(static_cast<std::uint64_t>(config.seed), "td3_replay"),
        action_rng_(static_cast<std::uint64_t>(config.seed), "td3_action"),
        target_noise_rng_(static_cast<std::uint64_t>(config.seed), "td3_target_noise") {
    torch::manual_seed(derive_seed(static_cast<std::uint64_t>(config.seed), "td3_init"));
    const auto obs = static_cast<std::int64_t>(observation_size);
    const auto act = static_cast<std::int64_t>(action_size);
    const auto rew = static_cast<std::int64_t>(reward_size);
    const auto hidden = hidden_sizes(config.hidden_width, config.hidden_depth);
    actor_ = Mlp(MlpOptions{obs, hidden, act, 3e-3});
    actor_target_ = Mlp(MlpOptions{obs, hidden, act, 3e-3});
    critic1_ = VectorCritic(obs + act, hidden, rew);
    critic2_ = VectorCritic(obs + act, hidden, rew);
    critic1_target_ = VectorCritic(obs + act, hidden, rew);
    critic2_target_ = VectorCritic(obs + act, hidden, rew);
    hard_update(*actor_target_, *actor_);
    hard_update(*critic1_target_, *critic1_);
    hard_update(*critic2_target_, *critic2_);
    actor_parameters_ = FlatParameters({actor_->parameters()});
    critic_parameters_ = FlatParameters({critic1_->parameters(), critic2_->parameters()});
    target_parameters_ = FlatParameters({actor_target_->parameters(), critic1_target_->parameters(),
                                         critic2_target_->parameters()});
    actor_optimizer_ =
        std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{actor_parameters_.leaf()},
                                             torch::optim::AdamOptions(config.actor_learning_rate));
    critic_optimizer_ = std::make_unique<torch::optim::Adam>(
        std::vector<torch::Tensor>{critic_parameters_.leaf()},
        torch::optim::AdamOptions(config.critic_learning_rate));
    refresh_weights();
  }

  std::string algorithm() const override { return "td3"; }

  // Gaussian exploration noise is memoryless, so there is nothing to reset per episode.
  void begin_episode(std::uint64_t, bool) override { episode_step_ = 0; }

  std::vector<double> act(std::span<const double> observation, bool explore) override {
    if (observation.size() != observation_size_)
      throw std::invalid_argument(fmt::format("td3: observation has {} entries, expected {}",
                                              observation.size(), observation_size_));
    std::vector<double> action(action_size_);
    if (explore && buffer_.total_added() < static_cast<std::uint64_t>(config_.warmup_steps)) {
      for (double& a : action) a = action_rng_.uniform(-1.0, 1.0);
      return action;
    }
    torch::NoGradGuard no_grad;
    const auto mean = torch::tanh(actor_->forward(row_tensor(normaliser_.normalise(observation))));
    const auto mean_a = mean.accessor<float, 2>();
    for (std::size_t i = 0; i < action_size_; ++i) {
      const double noise = explore ? config_.exploration_noise * action_rng_.normal() : 0.0;
      const double a = mean_a[0][static_cast<std::int64_t>(i)] + noise;
      action[i] = std::clamp(a, -1.0, 1.0);
    }
    return action;
  }

  void observe(const Transition& transition) override {
    buffer_.add(transition, episode_step_);
    normaliser_.update(transition.observation);
    ++episode_step_;
  }

  void end_episode(std::span<const double>) override { episode_step_ = 0; }

  UpdateStats maybe_update(std::uint64_t env_step) override {
    apply_learning_rate_schedule(*actor_optimizer_, *critic_optimizer_, env_step, config_);
    return detail::run_off_policy_updates(
        env_step, last_env_step_, config_.update_every, config_.warmup_steps,
        config_.gradient_steps, buffer_.size() >= static_cast<std::size_t>(config_.batch_size),
        [this] { return gradient_step(); });
  }

  std::vector<double> weights() const override { return weights_; }

  void set_weights(std::span<const double> weights) override {
    if (weights.size() != reward_size_)
      throw std::invalid_argument(
          fmt::format("td3: {} weights given for {} objectives", weights.size(), reward_size_));
    check_weights(weights, "weights");
    weights_.assign(weights.begin(), weights.end());
    refresh_weights();
  }

  void save(const std::filesystem::path& dir) const override {
    CheckpointWriter writer(dir, algorithm());
    auto& m = writer.manifest();
    m["observation_size"] = observation_size_;
    m["action_size"] = action_size_;
    m["reward_size"] = reward_size_;
    m["hidden_width"] = config_.hidden_width;
    m["hidden_depth"] = config_.hidden_depth;
    m["weights"] = weights_;
    m["gradient_steps"] = gradient_steps_;
    m["last_env_step"] = last_env_step_;
    m["episode_step"] = episode_step_;
    m["critic_updates"] = critic_updates_;
    writer.add_module("actor", *actor_);
    writer.add_module("actor_target", *actor_target_);
    writer.add_module("critic1", *critic1_);
    writer.add_module("critic2", *critic2_);
    writer.add_module("critic1_target", *critic1_target_);
    writer.add_module("critic2_target", *critic2_target_);
    writer.add_optimizer("actor_optimizer", *actor_optimizer_);
    writer.add_optimizer("critic_optimizer", *critic_optimizer_);
    std::ostringstream buffer, normaliser;
    buffer_.write(buffer);
    normaliser_.write(normaliser);
    writer.add_blob("replay", buffer.str());
    writer.add_blob("normaliser", normaliser.str());
    writer.add_rng("replay_rng", replay_rng_);
    writer.add_rng("action_rng", action_rng_);
    writer.add_rng("target_noise_rng", target_noise_rng_);
    writer.commit();
  }

  void load(const std::filesystem::path& dir) override {
    CheckpointReader reader(dir, algorithm());
    reader.require("observation_size", observation_size_);
    reader.require("action_size", action_size_);
    reader.require("reward_size", reward_size_);
    reader.require("hidden_width", config_.hidden_width);
    reader.require("hidden_depth", config_.hidden_depth);
    reader.load_module("actor", *actor_);
    reader.load_module("actor_target", *actor_target_);
    reader.load_module("critic1", *critic1_);
    reader.load_module("critic2", *critic2_);
    reader.load_module("critic1_target", *critic1_target_);
    reader.load_module("critic2_target", *critic2_target_);
    reader.load_optimizer("actor_optimizer", *actor_optimizer_);
    reader.load_optimizer("critic_optimizer", *critic_optimizer_);
    std::istringstream buffer(reader.blob("replay")), normaliser(reader.blob("normaliser"));
    buffer_.read(buffer);
    normaliser_.read(normaliser);
    replay_rng_ = reader.rng("replay_rng");
    action_rng_ = reader.rng("action_rng");
    target_noise_rng_ = reader.rng("target_noise_rng");
    const auto& m = reader.manifest();
    weights_ = m.at("weights").get<std::vector<double>>();
    refresh_weights();
    gradient_steps_ = m.at("gradient_steps").get<std::uint64_t>();
    last_env_step_ = m.at("last_env_step").get<std::uint64_t>();
    episode_step_ = m.at("episode_step").get<std::size_t>();
    critic_updates_ = m.at("critic_updates").get<std::uint64_t>();
  }

 private:
  void refresh_weights() {
    weights_tensor_ =
        torch::tensor(std::vector<float>(weights_.begin(), weights_.end()), torch::kFloat32);
  }

  std::pair<double, double> gradient_step() {
    const auto batch_size = config_.batch_size;
    const ReplayBatch batch = buffer_.sample(static_cast<std::size_t>(batch_size), replay_rng_);
    const auto observation = normaliser_.normalise(batch.observation);
    const auto next_observation = normaliser_.normalise(batch.next_observation);

    torch::Tensor target;
    {
      torch::NoGradGuard no_grad;
      std::vector<float> z(static_cast<std::size_t>(batch_size) * action_size_);
      for (float& v : z) v = static_cast<float>(target_noise_rng_.normal());
      const auto normal = torch::tensor(z, torch::kFloat32)
                              .reshape({batch_size, static_cast<std::int64_t>(action_size_)});
      const auto next_action =
          smoothed_target_action(torch::tanh(actor_target_->forward(next_observation)), normal,
                                 config_.target_noise, config_.target_noise_clip);
      const auto next_q = twin_min_target(critic1_target_->forward({next_observation, next_action}),
                                          critic2_target_->forward({next_observation, next_action}),
                                          weights_tensor_);
      target = batch.reward + config_.discount * (1.0 - batch.terminated) * next_q;
    }
    const auto q1 = critic1_->forward({observation, batch.action});
    const auto q2 = critic2_->forward({observation, batch.action});
    const auto critic_loss =
        (q1 - target).pow(2).sum(-1).mean() + (q2 - target).pow(2).sum(-1).mean();
    critic_parameters_.zero_grad();
    critic_loss.backward();
    critic_optimizer_->step();
    ++critic_updates_;
    ++gradient_steps_;

    // Delayed policy updates (Fujimoto et al. 2018, Section 5.2): actor and targets every
    // policy_delay critic updates; the actor maximises the first critic.
    if (critic_updates_ % static_cast<std::uint64_t>(config_.policy_delay) != 0)
      return {critic_loss.item<double>(), last_actor_loss_};
    const auto action = torch::tanh(actor_->forward(observation));
    const auto actor_loss =
        -scalarise(critic1_->forward({observation, action}), weights_tensor_).mean();
    actor_parameters_.zero_grad();
    actor_loss.backward();
    actor_optimizer_->step();
    soft_update(target_parameters_.groups(0, 0), actor_parameters_.data(), config_.soft_update);
    soft_update(target_parameters_.groups(1, 2), critic_parameters_.data(), config_.soft_update);
    last_actor_loss_ = actor_loss.item<double>();
    return {critic_loss.item<double>(), last_actor_loss_};
  }

  AgentConfig config_;
  std::size_t observation_size_, action_size_, reward_size_;
  std::vector<double> weights_;
  torch::Tensor weights_tensor_;
  ObservationNormaliser normaliser_;
  ReplayBuffer buffer_;
  Rng replay_rng_, action_rng_, target_noise_rng_;
  Mlp actor_{nullptr}, actor_target_{nullptr};
  VectorCritic critic1_{nullptr}, critic2_{nullptr}, critic1_target_{nullptr},
      critic2_target_{nullptr};
  // Targets: actor, critic 1, critic 2 (the critics' tensor holds critic 1 then critic 2).
  FlatParameters actor_parameters_, critic_parameters_, target_parameters_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_;
  std::uint64_t gradient_steps_ = 0;
  std::uint64_t critic_updates_ = 0;
  double last_actor_loss_ = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t last_env_step_ = 0;
  std::size_t episode_step_ = 0;
};

}  // namespace

torch::Tensor smoothed_target_action(const torch::Tensor& target_action,
                                     const torch::Tensor& standard_normal, double noise_std,
                                     double noise_clip) {
  const auto noise = (noise_std * standard_normal).clamp(-noise_clip, noise_clip);
  return (target_action + noise).clamp(-1.0, 1.0);
}

torch::Tensor twin_min_target(const torch::Tensor& q1, const torch::Tensor& q2,
                              const torch::Tensor& weights) {
  const auto first_smaller = scalarise(q1, weights) <= scalarise(q2, weights);  // [B, 1]
  return torch::where(first_smaller, q1, q2);
}

std::unique_ptr<Agent> make_td3_agent(const AgentConfig& config, std::size_t observation_size,
                                      std::size_t action_size, std::size_t reward_size) {
  return std::make_unique<Td3Agent>(config, observation_size, action_size, reward_size);
}

}  // namespace ssmc::drl
