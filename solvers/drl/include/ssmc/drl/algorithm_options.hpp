#pragma once
// The parameters each deep-RL algorithm has for itself, one section of AgentConfig each
// (agent.sac, agent.bandit, agent.transsac, agent.ddpg, agent.td3, agent.ppo). Defaults are the
// paper's (Section V-A: 8 heads, expansion 8, epsilon 0.1, varpi 10000) and Table III's for the
// comparison algorithms (OU noise 0.15/0.2, TD3 delay 2 and target noise 0.2 clipped at 0.5, PPO
// clip 0.2, GAE lambda 0.9, entropy coefficient 0.01); values the paper leaves open carry their
// source beside them.
#include <cstdint>
#include <vector>

#include "ssmc/parameter_table.hpp"

namespace ssmc::drl {

// SAC and TransSAC.
struct SacOptions {
  // Entropy temperature: automatic tuning to a target entropy of -|A| (Haarnoja et al. 2018b).
  double alpha = 0.2;  // initial (or fixed, when alpha_auto is false) temperature
  bool alpha_auto = true;
  double target_entropy_per_action = -1.0;
  // The forward and backward passes of the heads (actor, Q's, V) and of TransSAC's encoder by
  // hand over BLAS (fused_sac_heads.hpp, fused_encoder.hpp) rather than by LibTorch autograd; the
  // same update to float rounding, faster at these sizes (docs/drl.md). LibTorch still holds the
  // parameters, runs Adam and the soft updates, and saves checkpoints.
  bool fused_heads = true;
  void describe(FieldList& fields);
};

// TransSAC's MAB weight scheme (Algorithm 3, docs/model.md), used when AgentConfig::mab is true.
struct MabOptions {
  std::vector<double> arms = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};  // tau_1 of each arm
  double epsilon = 0.1;  // the paper's epsilon-greedy exploration
  // The arm utility does not depend on the arm's own weight: the episode's mean reward scalarised
  // with these fixed reference weights (docs/model.md).
  std::vector<double> reference_weights = {0.5, 0.5};
  void describe(FieldList& fields);
};

// TransSAC's encoder (Eqs. 25-28). d_model and window chosen by measurement, see docs/drl.md.
struct TransSacOptions {
  std::int64_t model_dim = 32;
  std::int64_t window = 4;
  std::int64_t heads = 8;
  std::int64_t ff_expansion = 8;
  double positional_base = 10000.0;  // varpi of Eq. 25
  void describe(FieldList& fields);
};

// DDPG (Table III): Ornstein-Uhlenbeck exploration noise, reset per training episode.
struct DdpgOptions {
  double ou_theta = 0.15;
  double ou_sigma = 0.2;
  void describe(FieldList& fields);
};

// TD3 (Table III, Fujimoto et al. 2018).
struct Td3Options {
  std::int64_t policy_delay = 2;
  double target_noise = 0.2;
  double target_noise_clip = 0.5;
  double exploration_noise = 0.1;  // Gaussian action noise std (Fujimoto et al. 2018)
  void describe(FieldList& fields);
};

// PPO (Table III; rollout, epochs, value coefficient and gradient clip from Schulman et al.
// 2017's MuJoCo settings as Stable-Baselines3 takes them).
struct PpoOptions {
  double clip = 0.2;
  double gae_lambda = 0.9;
  double entropy_coefficient = 0.01;
  double value_coefficient = 0.5;
  double max_grad_norm = 0.5;
  std::int64_t rollout_steps = 2048;
  std::int64_t epochs = 10;
  std::int64_t minibatch_size = 64;
  void describe(FieldList& fields);
};

}  // namespace ssmc::drl
