#pragma once
// Critics with one output per objective (docs/model.md: Q_m and V_m for m = 1..M), so the
// scalarisation weight enters only the policy loss (Eq. 24) and a weight-conditioned agent can
// re-weight without retraining the critics' targets.
#include <cstdint>
#include <vector>

#include <torch/torch.h>

#include "ssmc/drl/mlp.hpp"

namespace ssmc::drl {

// Q(s, a) -> [B, M]. Inputs are concatenated along the last axis (observation, action and, for
// weight-conditioned agents, the weight).
class VectorCriticImpl : public torch::nn::Module {
 public:
  VectorCriticImpl(std::int64_t input_size, std::vector<std::int64_t> hidden_sizes,
                   std::int64_t objective_count);
  torch::Tensor forward(const std::vector<torch::Tensor>& inputs);
  std::int64_t objective_count() const { return objective_count_; }
  MlpImpl& body() { return *body_; }

 private:
  std::int64_t objective_count_;
  Mlp body_{nullptr};
};
TORCH_MODULE(VectorCritic);

}  // namespace ssmc::drl
