#pragma once
// K critics of the same shape with one output per objective (vector_critic.hpp), evaluated
// together: each layer's weights are stacked [K, in, out] so a layer is one batched matrix product
// (torch::baddbmm) for all members instead of K products, and K optimiser tensors instead of K
// per layer. SAC's twin soft Q networks use it (Eq. 22, clipped double Q). Members are initialised
// independently with nn::Linear's default distribution, U(-1/sqrt(in), 1/sqrt(in)) for weights
// and biases.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace ssmc::drl {

class EnsembleCriticImpl : public torch::nn::Module {
 public:
  EnsembleCriticImpl(std::int64_t members, std::int64_t input_size,
                     std::vector<std::int64_t> hidden_sizes, std::int64_t objective_count);
  // Inputs [B, ...] concatenated along the last axis -> [K, B, M]. frozen: the parameters enter as
  // constants, so backpropagation reaches the inputs (the policy's actions) but computes no
  // parameter gradients (the policy loss of Eq. 24).
  torch::Tensor forward(const std::vector<torch::Tensor>& inputs, bool frozen = false);
  std::int64_t members() const { return members_; }
  // Layer k's stacked weights [K, in, out] and biases [K, 1, out].
  std::size_t layer_count() const { return weights_.size(); }
  const torch::Tensor& weight(std::size_t k) const { return weights_[k]; }
  const torch::Tensor& bias(std::size_t k) const { return biases_[k]; }

 private:
  std::int64_t members_;
  std::vector<torch::Tensor> weights_, biases_;
};
TORCH_MODULE(EnsembleCritic);

}  // namespace ssmc::drl
