// The deterministic-actor off-policy family: TD3 and DDPG as one agent. DDPG is TD3 with one
// critic, an actor update at every critic update and no target policy smoothing (the way
// Stable-Baselines3 derives its DDPG from its TD3), with Lillicrap et al.'s Ornstein-Uhlenbeck
// exploration instead of Fujimoto et al.'s Gaussian noise (Table III keeps both papers' choices).
// Each variant draws from its own named random streams and keeps its own checkpoint layout, so a
// DDPG run gives the numbers it gave as a separate class, bit for bit.
#include "ssmc/drl/td3.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ssmc/drl/checkpoint.hpp"
#include "ssmc/drl/ddpg.hpp"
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

// What sets TD3 and DDPG apart (Fujimoto et al. 2018 against Lillicrap et al. 2016).
struct Variant {
  std::string name;     // algorithm(), the random streams' prefix, messages
  std::size_t critics;  // 2: clipped double-Q (twin_min_target); 1: the plain Bellman target
  // TD3's delayed policy updates (config.td3.policy_delay) and target policy smoothing
  // (config.td3.target_noise, target_noise_clip); DDPG updates the actor at every critic update.
  bool delayed_and_smoothed;
  // Exploration: Ornstein-Uhlenbeck (config.ddpg.ou_theta, ou_sigma; reset per training episode) or
  // memoryless Gaussian noise of std config.td3.exploration_noise.
  bool ornstein_uhlenbeck;
};

const Variant kTd3{"td3", 2, true, false};
const Variant kDdpg{"ddpg", 1, false, true};

class DeterministicActorCritic final : public Agent {
 public:
  DeterministicActorCritic(Variant variant, const AgentConfig& config, std::size_t observation_size,
                           std::size_t action_size, std::size_t reward_size)
      : variant_(std::move(variant)),
        config_(config),
        observation_size_(observation_size),
        action_size_(action_size),
        reward_size_(reward_size),
        weights_(config.resolved_weights(reward_size)),
        normaliser_(observation_size, config.normalise_observations),
        buffer_(static_cast<std::size_t>(config.replay_capacity), observation_size, action_size,
                reward_size),
        replay_rng_(seed(), variant_.name + "_replay"),
        action_rng_(seed(), variant_.name + "_action") {
    if (variant_.ornstein_uhlenbeck)
      ou_noise_.emplace(action_size, OuNoiseOptions{config.ddpg.ou_theta, config.ddpg.ou_sigma});
    if (variant_.delayed_and_smoothed)
      target_noise_rng_.emplace(seed(), variant_.name + "_target_noise");
    torch::manual_seed(derive_seed(seed(), variant_.name + "_init"));
    const auto obs = static_cast<std::int64_t>(observation_size);
    const auto act = static_cast<std::int64_t>(action_size);
    const auto rew = static_cast<std::int64_t>(reward_size);
    const auto hidden = hidden_sizes(config.hidden_width, config.hidden_depth);
    actor_ = Mlp(MlpOptions{obs, hidden, act, 3e-3});
    actor_target_ = Mlp(MlpOptions{obs, hidden, act, 3e-3});
    for (std::size_t k = 0; k < variant_.critics; ++k)
      critics_.push_back(VectorCritic(obs + act, hidden, rew));
    for (std::size_t k = 0; k < variant_.critics; ++k)
      critic_targets_.push_back(VectorCritic(obs + act, hidden, rew));
    hard_update(*actor_target_, *actor_);
    for (std::size_t k = 0; k < variant_.critics; ++k)
      hard_update(*critic_targets_[k], *critics_[k]);
    actor_parameters_ = FlatParameters({actor_->parameters()});
    std::vector<std::vector<torch::Tensor>> critic_groups,
        target_groups{actor_target_->parameters()};
    for (std::size_t k = 0; k < variant_.critics; ++k) {
      critic_groups.push_back(critics_[k]->parameters());
      target_groups.push_back(critic_targets_[k]->parameters());
    }
    critic_parameters_ = FlatParameters(critic_groups);
    target_parameters_ = FlatParameters(target_groups);
    actor_optimizer_ =
        std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{actor_parameters_.leaf()},
                                             torch::optim::AdamOptions(config.actor_learning_rate));
    critic_optimizer_ = std::make_unique<torch::optim::Adam>(
        std::vector<torch::Tensor>{critic_parameters_.leaf()},
        torch::optim::AdamOptions(config.critic_learning_rate));
    refresh_weights();
  }

  std::string algorithm() const override { return variant_.name; }

  // The OU process restarts at mu in every training episode; Gaussian noise is memoryless.
  // Evaluation acts without noise.
  void begin_episode(std::uint64_t episode_seed, bool training) override {
    if (training && ou_noise_) ou_noise_->reset(episode_seed);
    episode_step_ = 0;
  }

  std::vector<double> act(std::span<const double> observation, bool explore) override {
    if (observation.size() != observation_size_)
      throw std::invalid_argument(fmt::format("{}: observation has {} entries, expected {}",
                                              variant_.name, observation.size(),
                                              observation_size_));
    std::vector<double> action(action_size_);
    if (explore && buffer_.total_added() < static_cast<std::uint64_t>(config_.warmup_steps)) {
      for (double& a : action) a = action_rng_.uniform(-1.0, 1.0);
      return action;
    }
    torch::NoGradGuard no_grad;
    const auto mean = torch::tanh(actor_->forward(row_tensor(normaliser_.normalise(observation))));
    const auto mean_a = mean.accessor<float, 2>();
    const std::vector<double>* ou = explore && ou_noise_ ? &ou_noise_->sample() : nullptr;
    for (std::size_t i = 0; i < action_size_; ++i) {
      double noise = 0.0;
      if (ou)
        noise = (*ou)[i];
      else if (explore)
        noise = config_.td3.exploration_noise * action_rng_.normal();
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
    weights_ = agent_weights(weights, reward_size_, algorithm());
    refresh_weights();
  }

  void save(const std::filesystem::path& dir) const override {
    // A writer only reads the members.
    save_members(dir, algorithm(), [this](CheckpointMembers& m) {
      const_cast<DeterministicActorCritic&>(*this).members(m);
    });
  }

  void load(const std::filesystem::path& dir) override {
    load_members(dir, algorithm(), [this](CheckpointMembers& m) { members(m); });
    refresh_weights();
  }

 private:
  // Every checkpointed member, once: save() walks it with a writer, load() with a reader.
  void members(CheckpointMembers& m) {
    m.fixed("observation_size", observation_size_);
    m.fixed("action_size", action_size_);
    m.fixed("reward_size", reward_size_);
    m.fixed("hidden_width", config_.hidden_width);
    m.fixed("hidden_depth", config_.hidden_depth);
    m.value("weights", weights_);
    m.value("gradient_steps", gradient_steps_);
    m.value("last_env_step", last_env_step_);
    m.value("episode_step", episode_step_);
    // Every gradient step updates the critics once; TD3's checkpoints have always named the count
    // of critic updates too.
    if (variant_.delayed_and_smoothed) m.note("critic_updates", gradient_steps_);
    if (ou_noise_) {
      std::uint64_t ou_seed = ou_noise_->seed(), ou_steps = ou_noise_->steps();
      m.value("ou_seed", ou_seed);
      m.value("ou_steps", ou_steps);
      if (m.loading()) ou_noise_->restore(ou_seed, ou_steps);
    }
    m.module("actor", *actor_);
    m.module("actor_target", *actor_target_);
    for (std::size_t k = 0; k < variant_.critics; ++k) m.module(critic_name(k), *critics_[k]);
    for (std::size_t k = 0; k < variant_.critics; ++k)
      m.module(critic_name(k) + "_target", *critic_targets_[k]);
    m.optimizer("actor_optimizer", *actor_optimizer_);
    m.optimizer("critic_optimizer", *critic_optimizer_);
    m.blob("replay", buffer_);
    m.blob("normaliser", normaliser_);
    m.rng("replay_rng", replay_rng_);
    m.rng("action_rng", action_rng_);
    if (target_noise_rng_) m.rng("target_noise_rng", *target_noise_rng_);
  }

  std::uint64_t seed() const { return static_cast<std::uint64_t>(config_.seed); }

  // The checkpoint names: "critic" for DDPG's one, "critic1", "critic2" for TD3's twins.
  std::string critic_name(std::size_t k) const {
    return variant_.critics == 1 ? std::string("critic") : "critic" + std::to_string(k + 1);
  }

  void refresh_weights() {
    weights_tensor_ =
        torch::tensor(std::vector<float>(weights_.begin(), weights_.end()), torch::kFloat32);
  }

  // The Bellman target of every critic: y = r + γ (1 − d) Q'(s', a'), with a' the target actor's
  // action (smoothed for TD3) and Q' the one target critic or the twins' clipped minimum.
  torch::Tensor bellman_target(const ReplayBatch& batch, const torch::Tensor& next_observation) {
    torch::NoGradGuard no_grad;
    torch::Tensor next_action = torch::tanh(actor_target_->forward(next_observation));
    if (variant_.delayed_and_smoothed) {
      const auto batch_size = config_.batch_size;
      std::vector<float> z(static_cast<std::size_t>(batch_size) * action_size_);
      for (float& v : z) v = static_cast<float>(target_noise_rng_->normal());
      const auto normal = torch::tensor(z, torch::kFloat32)
                              .reshape({batch_size, static_cast<std::int64_t>(action_size_)});
      next_action = smoothed_target_action(next_action, normal, config_.td3.target_noise,
                                           config_.td3.target_noise_clip);
    }
    const torch::Tensor next_q =
        variant_.critics == 1
            ? critic_targets_[0]->forward({next_observation, next_action})
            : twin_min_target(critic_targets_[0]->forward({next_observation, next_action}),
                              critic_targets_[1]->forward({next_observation, next_action}),
                              weights_tensor_);
    return batch.reward + config_.discount * (1.0 - batch.terminated) * next_q;
  }

  std::pair<double, double> gradient_step() {
    const ReplayBatch batch =
        buffer_.sample(static_cast<std::size_t>(config_.batch_size), replay_rng_);
    const auto observation = normaliser_.normalise(batch.observation);
    const auto next_observation = normaliser_.normalise(batch.next_observation);
    const torch::Tensor target = bellman_target(batch, next_observation);

    torch::Tensor critic_loss;
    for (std::size_t k = 0; k < variant_.critics; ++k) {
      const auto q = critics_[k]->forward({observation, batch.action});
      const auto loss = (q - target).pow(2).sum(-1).mean();
      critic_loss = k == 0 ? loss : critic_loss + loss;
    }
    critic_parameters_.zero_grad();
    critic_loss.backward();
    critic_optimizer_->step();
    ++gradient_steps_;

    // Delayed policy updates (Fujimoto et al. 2018, Section 5.2): actor and targets every
    // policy_delay critic updates; the actor maximises the first critic.
    const auto delay =
        variant_.delayed_and_smoothed ? static_cast<std::uint64_t>(config_.td3.policy_delay) : 1u;
    if (gradient_steps_ % delay != 0) return {critic_loss.item<double>(), last_actor_loss_};
    const auto action = torch::tanh(actor_->forward(observation));
    const auto actor_loss =
        -scalarise(critics_[0]->forward({observation, action}), weights_tensor_).mean();
    actor_parameters_.zero_grad();
    actor_loss.backward();
    actor_optimizer_->step();
    soft_update(target_parameters_.groups(0, 0), actor_parameters_.data(), config_.soft_update);
    soft_update(target_parameters_.groups(1, variant_.critics), critic_parameters_.data(),
                config_.soft_update);
    last_actor_loss_ = actor_loss.item<double>();
    return {critic_loss.item<double>(), last_actor_loss_};
  }

  Variant variant_;
  AgentConfig config_;
  std::size_t observation_size_, action_size_, reward_size_;
  std::vector<double> weights_;
  torch::Tensor weights_tensor_;
  ObservationNormaliser normaliser_;
  ReplayBuffer buffer_;
  Rng replay_rng_, action_rng_;
  std::optional<Rng> target_noise_rng_;  // TD3's target policy smoothing
  std::optional<OuNoise> ou_noise_;      // DDPG's exploration
  Mlp actor_{nullptr}, actor_target_{nullptr};
  std::vector<VectorCritic> critics_, critic_targets_;
  // Targets: actor, then the critics (the critics' tensor holds critic 1 then critic 2).
  FlatParameters actor_parameters_, critic_parameters_, target_parameters_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_;
  std::uint64_t gradient_steps_ = 0;  // = critic updates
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
  return std::make_unique<DeterministicActorCritic>(kTd3, config, observation_size, action_size,
                                                    reward_size);
}

std::unique_ptr<Agent> make_ddpg_agent(const AgentConfig& config, std::size_t observation_size,
                                       std::size_t action_size, std::size_t reward_size) {
  return std::make_unique<DeterministicActorCritic>(kDdpg, config, observation_size, action_size,
                                                    reward_size);
}

}  // namespace ssmc::drl
