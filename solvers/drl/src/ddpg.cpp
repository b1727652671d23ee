#include "ssmc/drl/ddpg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "ssmc/drl/checkpoint.hpp"
#include "ssmc/drl/detail/off_policy_updates.hpp"
#include "ssmc/drl/flat_parameters.hpp"
#include "ssmc/drl/learning_rate_schedule.hpp"
#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/observation_normaliser.hpp"
#include "ssmc/drl/ou_noise.hpp"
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

class DdpgAgent final : public Agent {
 public:
  DdpgAgent(const AgentConfig& config, std::size_t observation_size, std::size_t action_size,
            std::size_t reward_size)
      : config_(config),
        observation_size_(observation_size),
        action_size_(action_size),
        reward_size_(reward_size),
        weights_(config.resolved_weights(reward_size)),
        normaliser_(observation_size, config.normalise_observations),
        buffer_(static_cast<std::size_t>(config.replay_capacity), observation_size, action_size,
                reward_size),
        noise_(action_size, OuNoiseOptions{config.ou_theta, config.ou_sigma}),
        replay_rng_(static_cast<std::uint64_t>(config.seed), "ddpg_replay"),
        action_rng_(static_cast<std::uint64_t>(config.seed), "ddpg_action") {
    torch::manual_seed(derive_seed(static_cast<std::uint64_t>(config.seed), "ddpg_init"));
    const auto obs = static_cast<std::int64_t>(observation_size);
    const auto act = static_cast<std::int64_t>(action_size);
    const auto rew = static_cast<std::int64_t>(reward_size);
    const auto hidden = hidden_sizes(config.hidden_width, config.hidden_depth);
    actor_ = Mlp(MlpOptions{obs, hidden, act, 3e-3});
    actor_target_ = Mlp(MlpOptions{obs, hidden, act, 3e-3});
    critic_ = VectorCritic(obs + act, hidden, rew);
    critic_target_ = VectorCritic(obs + act, hidden, rew);
    hard_update(*actor_target_, *actor_);
    hard_update(*critic_target_, *critic_);
    actor_parameters_ = FlatParameters({actor_->parameters()});
    critic_parameters_ = FlatParameters({critic_->parameters()});
    target_parameters_ =
        FlatParameters({actor_target_->parameters(), critic_target_->parameters()});
    actor_optimizer_ =
        std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{actor_parameters_.leaf()},
                                             torch::optim::AdamOptions(config.actor_learning_rate));
    critic_optimizer_ = std::make_unique<torch::optim::Adam>(
        std::vector<torch::Tensor>{critic_parameters_.leaf()},
        torch::optim::AdamOptions(config.critic_learning_rate));
    refresh_weights();
  }

  std::string algorithm() const override { return "ddpg"; }

  // The OU process restarts at mu in every training episode; evaluation acts without noise.
  void begin_episode(std::uint64_t episode_seed, bool training) override {
    if (training) noise_.reset(episode_seed);
    episode_step_ = 0;
  }

  std::vector<double> act(std::span<const double> observation, bool explore) override {
    if (observation.size() != observation_size_)
      throw std::invalid_argument(fmt::format("ddpg: observation has {} entries, expected {}",
                                              observation.size(), observation_size_));
    std::vector<double> action(action_size_);
    if (explore && buffer_.total_added() < static_cast<std::uint64_t>(config_.warmup_steps)) {
      for (double& a : action) a = action_rng_.uniform(-1.0, 1.0);
      return action;
    }
    torch::NoGradGuard no_grad;
    const auto mean = torch::tanh(actor_->forward(row_tensor(normaliser_.normalise(observation))));
    const auto mean_a = mean.accessor<float, 2>();
    const std::vector<double>* noise = explore ? &noise_.sample() : nullptr;
    for (std::size_t i = 0; i < action_size_; ++i) {
      const double a = mean_a[0][static_cast<std::int64_t>(i)] + (noise ? (*noise)[i] : 0.0);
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
          fmt::format("ddpg: {} weights given for {} objectives", weights.size(), reward_size_));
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
    m["ou_seed"] = noise_.seed();
    m["ou_steps"] = noise_.steps();
    writer.add_module("actor", *actor_);
    writer.add_module("actor_target", *actor_target_);
    writer.add_module("critic", *critic_);
    writer.add_module("critic_target", *critic_target_);
    writer.add_optimizer("actor_optimizer", *actor_optimizer_);
    writer.add_optimizer("critic_optimizer", *critic_optimizer_);
    std::ostringstream buffer, normaliser;
    buffer_.write(buffer);
    normaliser_.write(normaliser);
    writer.add_blob("replay", buffer.str());
    writer.add_blob("normaliser", normaliser.str());
    writer.add_rng("replay_rng", replay_rng_);
    writer.add_rng("action_rng", action_rng_);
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
    reader.load_module("critic", *critic_);
    reader.load_module("critic_target", *critic_target_);
    reader.load_optimizer("actor_optimizer", *actor_optimizer_);
    reader.load_optimizer("critic_optimizer", *critic_optimizer_);
    std::istringstream buffer(reader.blob("replay")), normaliser(reader.blob("normaliser"));
    buffer_.read(buffer);
    normaliser_.read(normaliser);
    replay_rng_ = reader.rng("replay_rng");
    action_rng_ = reader.rng("action_rng");
    const auto& m = reader.manifest();
    weights_ = m.at("weights").get<std::vector<double>>();
    refresh_weights();
    gradient_steps_ = m.at("gradient_steps").get<std::uint64_t>();
    last_env_step_ = m.at("last_env_step").get<std::uint64_t>();
    episode_step_ = m.at("episode_step").get<std::size_t>();
    noise_.restore(m.at("ou_seed").get<std::uint64_t>(), m.at("ou_steps").get<std::uint64_t>());
  }

 private:
  void refresh_weights() {
    weights_tensor_ =
        torch::tensor(std::vector<float>(weights_.begin(), weights_.end()), torch::kFloat32);
  }

  std::pair<double, double> gradient_step() {
    const ReplayBatch batch =
        buffer_.sample(static_cast<std::size_t>(config_.batch_size), replay_rng_);
    const auto observation = normaliser_.normalise(batch.observation);
    const auto next_observation = normaliser_.normalise(batch.next_observation);

    torch::Tensor target;
    {
      torch::NoGradGuard no_grad;
      const auto next_action = torch::tanh(actor_target_->forward(next_observation));
      const auto next_q = critic_target_->forward({next_observation, next_action});
      target = batch.reward + config_.discount * (1.0 - batch.terminated) * next_q;
    }
    const auto q = critic_->forward({observation, batch.action});
    const auto critic_loss = (q - target).pow(2).sum(-1).mean();
    critic_parameters_.zero_grad();
    critic_loss.backward();
    critic_optimizer_->step();

    const auto action = torch::tanh(actor_->forward(observation));
    const auto actor_loss =
        -scalarise(critic_->forward({observation, action}), weights_tensor_).mean();
    actor_parameters_.zero_grad();
    actor_loss.backward();
    actor_optimizer_->step();

    soft_update(target_parameters_.groups(0, 0), actor_parameters_.data(), config_.soft_update);
    soft_update(target_parameters_.groups(1, 1), critic_parameters_.data(), config_.soft_update);
    ++gradient_steps_;
    return {critic_loss.item<double>(), actor_loss.item<double>()};
  }

  AgentConfig config_;
  std::size_t observation_size_, action_size_, reward_size_;
  std::vector<double> weights_;
  torch::Tensor weights_tensor_;
  ObservationNormaliser normaliser_;
  ReplayBuffer buffer_;
  OuNoise noise_;
  Rng replay_rng_, action_rng_;
  Mlp actor_{nullptr}, actor_target_{nullptr};
  VectorCritic critic_{nullptr}, critic_target_{nullptr};
  FlatParameters actor_parameters_, critic_parameters_,
      target_parameters_;  // targets: actor, critic
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_;
  std::uint64_t gradient_steps_ = 0;
  std::uint64_t last_env_step_ = 0;
  std::size_t episode_step_ = 0;
};

}  // namespace

std::unique_ptr<Agent> make_ddpg_agent(const AgentConfig& config, std::size_t observation_size,
                                       std::size_t action_size, std::size_t reward_size) {
  return std::make_unique<DdpgAgent>(config, observation_size, action_size, reward_size);
}

}  // namespace ssmc::drl
