#pragma once
// The parameters of one or more networks re-homed into a single contiguous tensor, and their
// gradients into another, so that an optimiser step, a gradient reset or a soft update is a few
// operations over all of them instead of a few per tensor. At the paper's sizes (2 x 128, batch
// 128) LibTorch's per-operation dispatch is the largest cost of an SAC step (docs/drl.md).
//
// Each parameter keeps its identity (modules, checkpoints and hard updates see the same tensors);
// its storage becomes a view of `data()` and its gradient a view of `gradient()`. Autograd then
// accumulates into those views in place, so the gradients must be reset with zero_grad() here and
// never set to none. The optimiser is given the single leaf tensor `leaf()`, whose gradient is
// `gradient()`.
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace ssmc::drl {

class FlatParameters {
 public:
  FlatParameters() = default;
  // Groups are laid out one after another in the given order (float32 parameters only;
  // std::invalid_argument otherwise). The values are kept.
  explicit FlatParameters(const std::vector<std::vector<torch::Tensor>>& groups);

  torch::Tensor& leaf() { return leaf_; }
  const torch::Tensor& data() const { return leaf_; }
  const torch::Tensor& gradient() const { return gradient_; }
  std::int64_t numel() const { return leaf_.defined() ? leaf_.numel() : 0; }
  // The contiguous range of groups [first, last] (inclusive) of data().
  torch::Tensor groups(std::size_t first, std::size_t last) const;
  void zero_grad();

 private:
  torch::Tensor leaf_, gradient_;
  std::vector<std::int64_t> group_offsets_;  // group g occupies [offsets[g], offsets[g + 1])
};

}  // namespace ssmc::drl
