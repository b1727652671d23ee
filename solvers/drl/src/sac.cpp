#include "ssmc/drl/sac.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ssmc/drl/checkpoint.hpp"
#include "ssmc/drl/learning_rate_schedule.hpp"
#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/drl/soft_update.hpp"
#include "ssmc/drl/tanh_gaussian.hpp"
#include "ssmc/drl/transsac.hpp"

namespace ssmc::drl {

namespace {

torch::Tensor to_tensor(std::span<const double> values) {
  torch::Tensor t = torch::empty({1, static_cast<std::int64_t>(values.size())});
  float* data = t.data_ptr<float>();
  for (std::size_t i = 0; i < values.size(); ++i) data[i] = static_cast<float>(values[i]);
  return t;
}

std::vector<double> to_vector(const torch::Tensor& row) {
  const torch::Tensor c = row.contiguous().to(torch::kFloat64);
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

}  // namespace

SacAgent::SacAgent(const AgentConfig& config, std::size_t observation_size, std::size_t action_size,
                   std::size_t reward_size, bool transformer)
    : config_(config),
      observation_size_(observation_size),
      action_size_(action_size),
      reward_size_(reward_size),
      transformer_(transformer),
      buffer_(static_cast<std::size_t>(config.replay_capacity), observation_size, action_size,
              reward_size),
      normaliser_(observation_size, config.normalise_observations),
      rng_(static_cast<std::uint64_t>(config.seed), "sac-agent") {
  config_.validate();
  weights_ = config_.resolved_weights(reward_size);
  // LibTorch's initialisers draw from its global generator; seed it from the agent's seed.
  torch::manual_seed(derive_seed(static_cast<std::uint64_t>(config.seed), "sac-init"));

  const auto obs = static_cast<std::int64_t>(observation_size);
  const auto act = static_cast<std::int64_t>(action_size);
  const auto m = static_cast<std::int64_t>(reward_size);
  const auto hidden = hidden_sizes(config_.hidden_width, config_.hidden_depth);
  if (transformer_) {
    const TransformerEncoderOptions options{obs + act,
                                            config_.transsac.model_dim,
                                            config_.transsac.heads,
                                            config_.transsac.ff_expansion,
                                            config_.transsac.window,
                                            config_.transsac.positional_base};
    encoder_ = register_encoder_pair(options);
  }
  feature_size_ = transformer_ ? config_.transsac.model_dim : obs;
  condition_size_ = config_.weight_conditioned ? m : 0;
  const std::int64_t x = feature_size_ + condition_size_;
  actor_ = Mlp(MlpOptions{x, hidden, 2 * act});
  q_ = EnsembleCritic(2, x + act, hidden, m);
  value_ = VectorCritic(x, hidden, m);
  value_target_ = VectorCritic(x, hidden, m);
  hard_update(*value_target_, *value_);
  log_alpha_ = std::log(config_.sac.alpha);
  target_entropy_ = config_.sac.target_entropy_per_action * double(action_size);

  std::vector<std::vector<torch::Tensor>> critics{value_->parameters()},
      targets{value_target_->parameters()};
  if (transformer_) {
    critics.push_back(encoder_->parameters());
    targets.push_back(encoder_target_->parameters());
  }
  critics.push_back(q_->parameters());
  actor_parameters_ = FlatParameters({actor_->parameters()});
  critic_parameters_ = FlatParameters(critics);
  target_parameters_ = FlatParameters(targets);
  actor_optimizer_ =
      std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{actor_parameters_.leaf()},
                                           torch::optim::AdamOptions(config_.actor_learning_rate));
  critic_optimizer_ =
      std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{critic_parameters_.leaf()},
                                           torch::optim::AdamOptions(config_.critic_learning_rate));
  alpha_optimizer_.learning_rate = config_.actor_learning_rate;

  // The MAB scheme chooses between weight vectors, so it needs several objectives; with one
  // objective (Pendulum) and with weight-conditioned training it is off.
  if (transformer_ && config_.uses_mab(reward_size))
    mab_ = MabWeightScheme::for_two_objectives(config_.bandit.arms, config_.bandit.epsilon,
                                               config_.bandit.reference_weights);
  previous_action_.assign(action_size, 0.0);
}

TransformerEncoder SacAgent::register_encoder_pair(const TransformerEncoderOptions& options) {
  TransformerEncoder online(options);
  encoder_target_ = TransformerEncoder(options);
  hard_update(*encoder_target_, *online);
  return online;
}

void SacAgent::begin_episode(std::uint64_t episode_seed, bool training) {
  window_.clear();
  previous_action_.assign(action_size_, 0.0);
  episode_step_ = 0;
  training_episode_ = training;
  if (!training) {
    if (mab_) weights_ = mab_->arm(mab_->greedy_arm());
    return;
  }
  if (config_.weight_conditioned) {
    Rng draw(static_cast<std::uint64_t>(config_.seed), "episode-weight", episode_seed);
    weights_ = to_vector(sample_simplex(1, draw)[0]);
    // The draw is in float; renormalised in double so the weights pass check_weights exactly.
    double sum = 0.0;
    for (double w : weights_) sum += w;
    for (double& w : weights_) w /= sum;
  } else if (mab_) {
    // Warm-up episodes act uniformly at random whatever the weight: they say nothing about an arm,
    // and scoring them let the luck of one random episode decide which arm the incremental mean
    // (Eq. 29) locked onto for the rest of the run.
    if (episode_began_after_warmup()) {
      current_arm_ = mab_->select(rng_);
      weights_ = mab_->arm(current_arm_);
    }
  }
}

torch::Tensor SacAgent::sample_simplex(std::int64_t rows, Rng& rng) const {
  // Uniform on the simplex: normalised standard exponentials (Dirichlet(1, ..., 1)).
  const auto m = static_cast<std::int64_t>(reward_size_);
  torch::Tensor w = torch::empty({rows, m});
  float* data = w.data_ptr<float>();
  for (std::int64_t r = 0; r < rows; ++r) {
    double sum = 0.0;
    for (std::int64_t k = 0; k < m; ++k)
      sum += (data[r * m + k] = float(-std::log1p(-rng.uniform())));
    for (std::int64_t k = 0; k < m; ++k) data[r * m + k] = float(data[r * m + k] / sum);
  }
  return w;
}

torch::Tensor SacAgent::condition(std::int64_t batch) {
  return config_.weight_conditioned ? sample_simplex(batch, rng_) : torch::Tensor();
}

std::vector<double> SacAgent::act(std::span<const double> observation, bool explore) {
  if (observation.size() != observation_size_)
    throw std::invalid_argument(fmt::format("{}: observation has {} entries, expected {}",
                                            algorithm(), observation.size(), observation_size_));
  std::vector<double> action(action_size_);
  if (transformer_) {
    std::vector<double> token(observation.begin(), observation.end());
    token.insert(token.end(), previous_action_.begin(), previous_action_.end());
    window_.push_back(std::move(token));
    if (window_.size() > static_cast<std::size_t>(config_.transsac.window)) window_.pop_front();
  }
  if (explore && env_steps_ < static_cast<std::uint64_t>(config_.warmup_steps)) {
    for (double& a : action) a = rng_.uniform(-1.0, 1.0);
  } else if (!explore) {
    const CopiedAt now{gradient_steps_, normaliser_.count(), loads_};
    if (eigen_actor_copied_at_ != now) {
      eigen_actor_.capture(normaliser_, transformer_ ? encoder_.get() : nullptr, *actor_,
                           observation_size_, action_size_);
      eigen_actor_copied_at_ = now;
    }
    const std::span<const double> condition =
        condition_size_ > 0 ? std::span<const double>(weights_) : std::span<const double>();
    action = transformer_ ? eigen_actor_.decide(window_, condition)
                          : eigen_actor_.decide(observation, condition);
  } else {
    torch::NoGradGuard no_grad;
    torch::Tensor x = act_features(to_tensor(observation));
    if (condition_size_ > 0) x = torch::cat({x, to_tensor(weights_)}, -1);
    const auto out = actor_->forward(x).chunk(2, -1);
    const torch::Tensor log_std = out[1].clamp(log_std_min, log_std_max);
    action = to_vector(
        torch::tanh(out[0] + torch::exp(log_std) * standard_normal(out[0].sizes(), rng_))[0]);
  }
  previous_action_ = action;
  return action;
}

torch::Tensor SacAgent::act_features(const torch::Tensor& observation) {
  if (!transformer_) return normaliser_.normalise(observation);
  const auto k = config_.transsac.window;
  const auto width = static_cast<std::int64_t>(observation_size_ + action_size_);
  torch::Tensor tokens = torch::zeros({1, k, width});
  torch::Tensor padding = torch::ones({1, k}, torch::kBool);
  const auto offset = k - static_cast<std::int64_t>(window_.size());
  auto acc = tokens.accessor<float, 3>();
  for (std::size_t j = 0; j < window_.size(); ++j) {
    for (std::int64_t c = 0; c < width; ++c)
      acc[0][offset + std::int64_t(j)][c] = static_cast<float>(window_[j][std::size_t(c)]);
    padding[0][offset + std::int64_t(j)] = false;
  }
  return features(tokens, padding, false);
}

torch::Tensor SacAgent::features(const torch::Tensor& input, const torch::Tensor& padding,
                                 bool target) {
  if (!transformer_) return normaliser_.normalise(input);
  const auto obs = static_cast<std::int64_t>(observation_size_);
  const torch::Tensor tokens =
      torch::cat({normaliser_.normalise(input.narrow(-1, 0, obs)),
                  input.narrow(-1, obs, static_cast<std::int64_t>(action_size_))},
                 -1);
  return (target ? encoder_target_ : encoder_)->forward(tokens, padding);
}

void SacAgent::gather_windows(const std::vector<std::size_t>& slots, torch::Tensor& tokens,
                              torch::Tensor& padding) const {
  // K + 1 positions: the window of s_t at positions 0..K-1 (s_t last) and the token of s_{t+1}
  // at position K, so the window of s_{t+1} is positions 1..K. Token j = (s_j, a_{j-1}), with
  // a zero previous action at episode start; positions before the episode start are padded.
  const auto k = static_cast<std::size_t>(config_.transsac.window);
  const std::size_t o = observation_size_, a = action_size_, width = o + a;
  const auto b = static_cast<std::int64_t>(slots.size());
  tokens = torch::zeros({b, std::int64_t(k + 1), std::int64_t(width)});
  padding = torch::ones({b, std::int64_t(k + 1)}, torch::kBool);
  float* data = tokens.data_ptr<float>();
  bool* pad = padding.data_ptr<bool>();
  std::vector<std::size_t> chain;
  for (std::size_t row = 0; row < slots.size(); ++row) {
    chain.assign(1, slots[row]);
    while (chain.size() < k + 1) {
      const auto p = buffer_.previous(chain.back());
      if (!p) break;
      chain.push_back(*p);
    }
    float* base = data + row * (k + 1) * width;
    for (std::size_t j = 0; j < std::min(chain.size(), k); ++j) {
      const std::size_t position = k - 1 - j;
      float* token = base + position * width;
      std::copy_n(buffer_.observation(chain[j]), o, token);
      if (j + 1 < chain.size()) std::copy_n(buffer_.action(chain[j + 1]), a, token + o);
      pad[row * (k + 1) + position] = false;
    }
    float* next = base + k * width;
    std::copy_n(buffer_.next_observation(slots[row]), o, next);
    std::copy_n(buffer_.action(slots[row]), a, next + o);
    pad[row * (k + 1) + k] = false;
  }
}

void SacAgent::observe(const Transition& t) {
  normaliser_.update(t.observation);
  buffer_.add(t, episode_step_);
  ++episode_step_;
  ++env_steps_;
}

bool SacAgent::episode_began_after_warmup() const {
  return env_steps_ - episode_step_ >= static_cast<std::uint64_t>(config_.warmup_steps);
}

void SacAgent::end_episode(std::span<const double> episode_reward_sum) {
  if (!training_episode_) return;
  ++episodes_;
  if (mab_ && episode_began_after_warmup() && episode_step_ > 0)
    mab_->update(current_arm_, mab_->utility(episode_reward_sum, episode_step_));
}

void SacAgent::set_weights(std::span<const double> weights) {
  weights_ = agent_weights(weights, reward_size_, algorithm());
}

double SacAgent::alpha() const {
  return std::exp(log_alpha_);
}

UpdateStats SacAgent::maybe_update(std::uint64_t env_step) {
  UpdateStats stats;
  if (buffer_.size() < static_cast<std::size_t>(config_.batch_size) ||
      env_steps_ < static_cast<std::uint64_t>(config_.warmup_steps) ||
      env_step % static_cast<std::uint64_t>(config_.update_every) != 0)
    return stats;
  apply_learning_rate_schedule(*actor_optimizer_, *critic_optimizer_, env_steps_, config_);
  std::array<double, 5> sum{};
  for (std::int64_t g = 0; g < config_.gradient_steps; ++g) {
    const auto losses = gradient_step();
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += losses[i];
  }
  stats.gradient_steps = static_cast<std::size_t>(config_.gradient_steps);
  const double n = double(config_.gradient_steps);
  stats.losses = {{"critic", sum[0] / n},
                  {"actor", sum[1] / n},
                  {"alpha", sum[2] / n},
                  {"entropy_coefficient", sum[3] / n},
                  {"q_mean", sum[4] / n}};
  return stats;
}

std::array<double, 5> SacAgent::gradient_step() {
  const std::vector<std::size_t> slots =
      buffer_.sample_slots(std::size_t(config_.batch_size), rng_);
  const ReplayBatch batch = buffer_.gather(slots);
  const double alpha = std::exp(log_alpha_);
  const HeadLosses losses = config_.sac.fused_heads ? fused_step(slots, batch, alpha)
                                                    : autograd_step(slots, batch, alpha);

  double alpha_loss_value = 0.0;
  if (config_.sac.alpha_auto) {
    // Loss -log(alpha) (mean log pi + target entropy); its gradient needs no autograd.
    const double entropy_gap = losses.log_prob_mean + target_entropy_;
    alpha_loss_value = -log_alpha_ * entropy_gap;
    alpha_optimizer_.step(log_alpha_, -entropy_gap);
  }

  // V-hat and the target encoder: the first groups of the critics' range (the encoder's
  // positional table is a constant buffer, equal in both since the hard update).
  soft_update(target_parameters_.data(), critic_parameters_.groups(0, transformer_ ? 1 : 0),
              config_.soft_update);
  ++gradient_steps_;
  return {losses.critic, losses.actor, alpha_loss_value, alpha, losses.q_min_mean};
}

torch::Tensor SacAgent::step_weights(torch::Tensor& x, torch::Tensor& x_next, std::int64_t rows) {
  if (condition_size_ == 0) return to_tensor(weights_);
  const torch::Tensor w = condition(rows);
  x = torch::cat({x, w}, -1);
  x_next = torch::cat({x_next, w}, -1);
  return w;
}

SacAgent::HeadLosses SacAgent::autograd_step(const std::vector<std::size_t>& slots,
                                             const ReplayBatch& batch, double alpha) {
  const auto b = static_cast<std::int64_t>(slots.size());
  torch::Tensor x, x_next;
  if (transformer_) {
    torch::Tensor tokens, padding;
    gather_windows(slots, tokens, padding);
    const auto k = config_.transsac.window;
    x = features(tokens.narrow(1, 0, k), padding.narrow(1, 0, k), false);
    torch::NoGradGuard no_grad;
    x_next = features(tokens.narrow(1, 1, k), padding.narrow(1, 1, k), true);
  } else {
    x = features(batch.observation, {}, false);
    x_next = features(batch.next_observation, {}, true);
  }
  const torch::Tensor w = step_weights(x, x_next, b);
  const torch::Tensor noise = standard_normal({b, static_cast<std::int64_t>(action_size_)}, rng_);
  const torch::Tensor x_detached = x.detach();

  // Policy (Eq. 24), on the critics before this step's update.
  const auto out = actor_->forward(x_detached).chunk(2, -1);
  const torch::Tensor log_std = out[1].clamp(log_std_min, log_std_max);
  const TanhGaussianSample pi = tanh_gaussian_sample(out[0], log_std, noise);
  // The critics enter as constants: the loss reaches the actor through the actions only.
  const torch::Tensor q_pi = q_->forward({x_detached, pi.action}, /*frozen=*/true);  // [2, B, M]
  const torch::Tensor q_min = std::get<0>(scalarise(q_pi, w).min(0));
  const torch::Tensor actor_loss = (alpha * pi.log_prob - q_min).mean();
  actor_parameters_.zero_grad();
  actor_loss.backward();
  actor_optimizer_->step();

  // Critics: V towards min Q - alpha log pi (Eq. 23), Q towards r + gamma V-hat(s') (Eq. 22).
  const torch::Tensor log_prob = pi.log_prob.detach();
  const torch::Tensor v_target = (std::get<0>(q_pi.detach().min(0)) - alpha * log_prob).detach();
  torch::Tensor q_target;
  {
    torch::NoGradGuard no_grad;
    q_target = batch.reward +
               config_.discount * (1.0 - batch.terminated) * value_target_->forward({x_next});
  }
  // Per member 0.5 * mean over the batch of the squared error summed over objectives.
  const torch::Tensor critic_loss =
      0.5 * (q_->forward({x, batch.action}) - q_target).pow(2).sum(-1).mean(-1).sum() +
      0.5 * (value_->forward({x}) - v_target).pow(2).sum(-1).mean();
  critic_parameters_.zero_grad();
  critic_loss.backward();
  critic_optimizer_->step();
  return {critic_loss.item<double>(), actor_loss.item<double>(), log_prob.mean().item<double>(),
          q_min.detach().mean().item<double>()};
}

SacAgent::HeadLosses SacAgent::fused_step(const std::vector<std::size_t>& slots,
                                          const ReplayBatch& batch, double alpha) {
  // The same draws in the same order as autograd_step: the batch, the weights, the noise.
  const auto b = static_cast<std::int64_t>(slots.size());
  torch::Tensor x, x_next;
  torch::Tensor windows, windows_next, padding, padding_next;
  if (transformer_) {
    torch::Tensor tokens, pad;
    gather_windows(slots, tokens, pad);
    const auto k = config_.transsac.window, obs = static_cast<std::int64_t>(observation_size_);
    const torch::Tensor normalised =
        torch::cat({normaliser_.normalise(tokens.narrow(-1, 0, obs)),
                    tokens.narrow(-1, obs, static_cast<std::int64_t>(action_size_))},
                   -1);
    windows = normalised.narrow(1, 0, k).contiguous();
    windows_next = normalised.narrow(1, 1, k).contiguous();
    padding = pad.narrow(1, 0, k).contiguous();
    padding_next = pad.narrow(1, 1, k).contiguous();
    fused_encoder_.bind(*encoder_);
    fused_target_encoder_.bind(*encoder_target_);
    const float* e = fused_encoder_.forward(windows.data_ptr<float>(), padding.data_ptr<bool>(),
                                            static_cast<int>(b));
    const float* e_next = fused_target_encoder_.forward(
        windows_next.data_ptr<float>(), padding_next.data_ptr<bool>(), static_cast<int>(b));
    x = torch::from_blob(const_cast<float*>(e), {b, feature_size_});
    x_next = torch::from_blob(const_cast<float*>(e_next), {b, feature_size_});
  } else {
    x = features(batch.observation, {}, false).contiguous();
    x_next = features(batch.next_observation, {}, true).contiguous();
  }
  const torch::Tensor w = step_weights(x, x_next, b);
  const torch::Tensor noise = standard_normal({b, static_cast<std::int64_t>(action_size_)}, rng_);
  const torch::Tensor terminated = batch.terminated.contiguous();

  fused_heads_.bind(*actor_, *q_, *value_, *value_target_);
  const FusedSacBatch fused{static_cast<int>(b),
                            x.data_ptr<float>(),
                            x_next.data_ptr<float>(),
                            batch.action.data_ptr<float>(),
                            batch.reward.data_ptr<float>(),
                            terminated.data_ptr<float>(),
                            noise.data_ptr<float>(),
                            w.data_ptr<float>(),
                            condition_size_ > 0};
  actor_parameters_.zero_grad();
  const FusedSacHeads::ActorResult actor = fused_heads_.actor_gradients(fused, alpha);
  actor_optimizer_->step();

  critic_parameters_.zero_grad();
  torch::Tensor x_grad;
  if (transformer_) x_grad = torch::empty({b, feature_size_ + condition_size_});
  const double critic = fused_heads_.critic_gradients(
      fused, alpha, config_.discount, transformer_ ? x_grad.data_ptr<float>() : nullptr);
  if (transformer_)  // on into the encoder, whose gradients are the critics' too
    fused_encoder_.backward(x_grad.narrow(1, 0, feature_size_).contiguous().data_ptr<float>());
  critic_optimizer_->step();
  return {critic, actor.loss, actor.log_prob_mean, actor.q_min_mean};
}

void SacAgent::members(CheckpointMembers& m) {
  m.fixed("observation_size", observation_size_);
  m.fixed("action_size", action_size_);
  m.fixed("reward_size", reward_size_);
  m.fixed("weight_conditioned", config_.weight_conditioned);
  m.note("config", config_to_json(config_));
  m.value("env_steps", env_steps_);
  m.value("gradient_steps", gradient_steps_);
  m.value("episodes", episodes_);
  m.value("weights", weights_);
  m.value("current_arm", current_arm_);
  m.module("actor", *actor_);
  m.module("q", *q_);
  m.module("value", *value_);
  m.module("value_target", *value_target_);
  if (transformer_) {
    m.module("encoder", *encoder_);
    m.module("encoder_target", *encoder_target_);
  }
  m.optimizer("actor", *actor_optimizer_);
  m.optimizer("critic", *critic_optimizer_);
  // log(alpha) and its Adam state: {log_alpha, first moment, second moment, steps}.
  std::array<double, 4> alpha{log_alpha_, alpha_optimizer_.first_moment,
                              alpha_optimizer_.second_moment, double(alpha_optimizer_.steps)};
  m.doubles("alpha", alpha);
  if (m.loading()) {
    log_alpha_ = alpha[0];
    alpha_optimizer_.first_moment = alpha[1];
    alpha_optimizer_.second_moment = alpha[2];
    alpha_optimizer_.steps = static_cast<std::int64_t>(alpha[3]);
  }
  m.blob("replay_buffer", buffer_);
  m.blob("normaliser", normaliser_);
  if (mab_) m.blob("mab", *mab_);
  m.rng("agent", rng_);
}

void SacAgent::save(const std::filesystem::path& dir) const {
  // A writer only reads the members.
  save_members(dir, algorithm(),
               [this](CheckpointMembers& m) { const_cast<SacAgent&>(*this).members(m); });
}

void SacAgent::load(const std::filesystem::path& dir) {
  load_members(dir, algorithm(), [this](CheckpointMembers& m) { members(m); });
}

std::unique_ptr<Agent> make_sac(const AgentConfig& config, std::size_t observation_size,
                                std::size_t action_size, std::size_t reward_size) {
  return std::make_unique<SacAgent>(config, observation_size, action_size, reward_size, false);
}

std::unique_ptr<Agent> make_transsac(const AgentConfig& config, std::size_t observation_size,
                                     std::size_t action_size, std::size_t reward_size) {
  return std::make_unique<SacAgent>(config, observation_size, action_size, reward_size, true);
}

}  // namespace ssmc::drl
