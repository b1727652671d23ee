#pragma once
// The gradients of SAC's heads (actor, twin soft Q, V; V-hat forward only) for one batch, written
// out by hand over FusedMlp instead of LibTorch autograd: the same losses as sac.cpp's LibTorch
// path, to float rounding (tests/drl/test_fused_sac_heads.cpp compares the two):
//   policy loss  mean_b [alpha log pi(a_b|x_b) - min_k sum_m tau_m Q_k,m(x_b, a_b)],
//                a_b = tanh(u_b), u_b = mu + sigma * noise_b                          (Eq. 24)
//   V target     min_k Q_k,m(x_b, a_b) - alpha log pi(a_b|x_b), per objective m       (Eq. 23)
//   Q target     r_b + gamma (1 - done_b) V-hat(x'_b)                                 (Eq. 22)
//   critic loss  sum_k 0.5 mean_b |Q_k(x_b, a^D_b) - q_b|^2 + 0.5 mean_b |V(x_b) - v_b|^2
// The hand-derived pieces: d log pi / du = 2 tanh(u) (the derivative of the correction
// 2 (u + softplus(-2u)) of tanh_gaussian.hpp), d log pi / d log sigma = -1 under the
// reparameterisation, d u / d log sigma = sigma * noise, and log sigma's clamp to [-20, 2] passing
// the gradient only inside the interval, as torch::clamp does.
#include <vector>

#include "ssmc/drl/ensemble_critic.hpp"
#include "ssmc/drl/fused_mlp.hpp"
#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/vector_critic.hpp"

namespace ssmc::drl {

// One batch, row-major float32, `rows` rows.
struct FusedSacBatch {
  int rows = 0;
  const float* x = nullptr;           // [rows, features]: the heads' input of s_t
  const float* x_next = nullptr;      // [rows, features]: of s_{t+1}
  const float* action = nullptr;      // [rows, actions]: the stored actions
  const float* reward = nullptr;      // [rows, objectives]
  const float* terminated = nullptr;  // [rows]
  const float* noise = nullptr;       // [rows, actions]: standard normal, the policy's draw
  const float* weights = nullptr;     // tau: [objectives], or [rows, objectives] when per_row
  bool per_row_weights = false;
};

class FusedSacHeads {
 public:
  struct ActorResult {
    double loss = 0.0;           // the policy loss (Eq. 24)
    double log_prob_mean = 0.0;  // mean log pi of the policy's actions (for alpha's step)
    double q_min_mean = 0.0;     // mean scalarised min-Q of those actions
  };

  // Points at the networks' parameters and gradients (call before every step: cheap).
  void bind(MlpImpl& actor, EnsembleCriticImpl& q, VectorCriticImpl& value,
            VectorCriticImpl& value_target);

  // Adds the policy loss's gradient into the actor's gradient memory (the caller zeroes it);
  // keeps the critics' values at the policy's actions for critic_gradients().
  ActorResult actor_gradients(const FusedSacBatch& batch, double alpha);
  // Adds the critic loss's gradient into the Q's and V's gradient memory and returns the loss.
  // `x_grad` [rows, features], when not null, receives dL/dx (TransSAC's encoder takes it).
  // Uses the values kept by the last actor_gradients() on the same batch.
  double critic_gradients(const FusedSacBatch& batch, double alpha, double discount, float* x_grad);

 private:
  FusedMlp actor_, value_, value_target_;
  std::vector<FusedMlp> q_;
  int features_ = 0, actions_ = 0, objectives_ = 0;
  // Scratch kept between steps.
  std::vector<float> q_input_, actor_grad_, action_grad_, input_grad_, output_grad_;
  std::vector<std::vector<float>> q_pi_;  // per member [rows, objectives] at the policy's actions
  std::vector<float> log_prob_;           // [rows]
};

}  // namespace ssmc::drl
