#pragma once
// Soft actor-critic as the paper writes it (Eqs. 20-24, Algorithm 1; Haarnoja et al. 2018a): two
// soft Q networks, a state-value network V and its soft-updated target V-hat, all with one output
// per objective (docs/model.md), and a tanh-Gaussian actor whose loss weighs the Q's by tau (Eq.
// 24).
//   V target     v_m  = min_k Q_k,m(s, a~pi) - alpha log pi(a|s)              (Eq. 23)
//   Q target     q_m  = r_m + gamma (1 - done) V-hat_m(s')                      (Eq. 22)
//   policy loss  alpha log pi(a|s) - min_k sum_m tau_m Q_k,m(s, a~pi)           (Eq. 24)
// The two Q's and their minimum follow Haarnoja et al. 2018a §4.2; alpha is tuned to a target
// entropy (Haarnoja et al. 2018b) unless alpha_auto is off. Q and V losses share one Adam step.
//
// The same class is TransSAC (transsac.hpp) when built with the transformer encoder: observations
// then reach the heads through the encoding of the latest K (state, previous action) tokens.
//
// The gradient step runs either on LibTorch autograd or, by default (config.sac.fused_heads), with
// the heads' and the encoder's forward and backward passes written out over BLAS
// (fused_sac_heads.hpp, fused_encoder.hpp): the same update to float rounding, about twice as fast
// (docs/drl.md).
//
// Weight-conditioned option: tau is appended to the inputs of actor, Q's and V. Training episodes
// draw tau uniformly on the simplex, and every sampled transition of an update gets its own fresh
// tau (the vector critics' targets are valid for any tau because rewards are stored as vectors).
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

#include "ssmc/drl/agent.hpp"
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/eigen_actor.hpp"
#include "ssmc/drl/ensemble_critic.hpp"
#include "ssmc/drl/flat_parameters.hpp"
#include "ssmc/drl/fused_encoder.hpp"
#include "ssmc/drl/fused_sac_heads.hpp"
#include "ssmc/drl/mab.hpp"
#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/observation_normaliser.hpp"
#include "ssmc/drl/replay_buffer.hpp"
#include "ssmc/drl/scalar_adam.hpp"
#include "ssmc/drl/transformer_encoder.hpp"
#include "ssmc/drl/vector_critic.hpp"

namespace ssmc::drl {

class CheckpointMembers;

class SacAgent final : public Agent {
 public:
  // transformer = true builds TransSAC (encoder, and the MAB scheme when config.mab).
  SacAgent(const AgentConfig& config, std::size_t observation_size, std::size_t action_size,
           std::size_t reward_size, bool transformer);

  std::string algorithm() const override { return transformer_ ? "transsac" : "sac"; }
  void begin_episode(std::uint64_t episode_seed, bool training) override;
  std::vector<double> act(std::span<const double> observation, bool explore) override;
  void observe(const Transition& transition) override;
  void end_episode(std::span<const double> episode_reward_sum) override;
  UpdateStats maybe_update(std::uint64_t env_step) override;
  std::vector<double> weights() const override { return weights_; }
  void set_weights(std::span<const double> weights) override;
  void save(const std::filesystem::path& dir) const override;
  void load(const std::filesystem::path& dir) override;

  // One gradient step on a sampled batch; returns {critic, actor, alpha} losses.
  // Losses (critic, actor, alpha), the entropy coefficient alpha and the mean scalarised
  // min-Q of the policy's actions, for the training log.
  std::array<double, 5> gradient_step();
  double alpha() const;
  const MabWeightScheme* mab() const { return mab_ ? &*mab_ : nullptr; }
  // The gradients left by the last gradient step: the actor's and the critics' (V, encoder, Q),
  // flat (for the test that compares the fused heads with LibTorch's autograd).
  torch::Tensor actor_gradient() const { return actor_parameters_.gradient(); }
  torch::Tensor critic_gradient() const { return critic_parameters_.gradient(); }

 private:
  // Every checkpointed member, once: save() walks it with a writer, load() with a reader.
  void members(CheckpointMembers& m);
  struct HeadLosses {
    double critic, actor, log_prob_mean, q_min_mean;
  };
  // The actor's and the critics' step on one batch: by LibTorch autograd, or with the heads and
  // the encoder by hand (FusedSacHeads, FusedEncoder; config.sac.fused_heads).
  HeadLosses autograd_step(const std::vector<std::size_t>& slots, const ReplayBatch& batch,
                           double alpha);
  HeadLosses fused_step(const std::vector<std::size_t>& slots, const ReplayBatch& batch,
                        double alpha);
  // The weights tau of a step: the agent's own, or when weight-conditioned a fresh draw per row
  // (the draw after the batch's), appended to both inputs.
  torch::Tensor step_weights(torch::Tensor& x, torch::Tensor& x_next, std::int64_t rows);
  torch::Tensor features(const torch::Tensor& tokens_or_obs, const torch::Tensor& padding,
                         bool target);
  torch::Tensor act_features(const torch::Tensor& observation);
  // Window tensors of K + 1 tokens for sampled slots (see sac.cpp).
  void gather_windows(const std::vector<std::size_t>& slots, torch::Tensor& tokens,
                      torch::Tensor& padding) const;
  torch::Tensor condition(std::int64_t batch);
  torch::Tensor sample_simplex(std::int64_t rows, Rng& rng) const;
  TransformerEncoder register_encoder_pair(const TransformerEncoderOptions& options);
  // Whether this training episode began after the warm-up (the MAB draws and scores only those).
  bool episode_began_after_warmup() const;

  AgentConfig config_;
  std::size_t observation_size_, action_size_, reward_size_;
  bool transformer_;
  std::int64_t feature_size_ = 0, condition_size_ = 0;

  Mlp actor_{nullptr};
  EnsembleCritic q_{nullptr};  // the twin soft Q networks, [2, B, M]
  VectorCritic value_{nullptr}, value_target_{nullptr};
  TransformerEncoder encoder_{nullptr}, encoder_target_{nullptr};
  double log_alpha_ = 0.0;
  ScalarAdam alpha_optimizer_;
  // Actor; critics as (V, encoder, Q) so V and the encoder are one range; their targets.
  FlatParameters actor_parameters_, critic_parameters_, target_parameters_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_;
  double target_entropy_ = 0.0;
  FusedSacHeads fused_heads_;
  FusedEncoder fused_encoder_, fused_target_encoder_;

  ReplayBuffer buffer_;
  ObservationNormaliser normaliser_;
  std::optional<MabWeightScheme> mab_;
  Rng rng_;

  std::vector<double> weights_;
  std::size_t current_arm_ = 0;
  bool training_episode_ = false;
  std::size_t episode_step_ = 0;
  std::uint64_t env_steps_ = 0, gradient_steps_ = 0, episodes_ = 0;

  // Acting window: the latest K tokens (raw observation, previous action) of this episode.
  std::deque<std::vector<double>> window_;
  // Deterministic decisions (evaluation, deployment) run on an Eigen copy of the actor, taken
  // again when a gradient step, a normaliser update or a load has changed what it copies.
  EigenActor eigen_actor_;
  struct CopiedAt {
    std::uint64_t gradient_steps, normaliser_count, loads;
    bool operator==(const CopiedAt&) const = default;
  };
  std::optional<CopiedAt> eigen_actor_copied_at_;
  std::uint64_t loads_ = 0;
  std::vector<double> previous_action_;
};

std::unique_ptr<Agent> make_sac(const AgentConfig& config, std::size_t observation_size,
                                std::size_t action_size, std::size_t reward_size);

}  // namespace ssmc::drl
