#include "ssmc/drl/flat_parameters.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ssmc::drl {

FlatParameters::FlatParameters(const std::vector<std::vector<torch::Tensor>>& groups) {
  group_offsets_.push_back(0);
  for (const auto& group : groups) {
    std::int64_t n = 0;
    for (const auto& p : group) {
      if (p.scalar_type() != torch::kFloat32)
        throw std::invalid_argument(
            fmt::format("flat parameters: a parameter of type {} (only float32 is supported)",
                        c10::toString(p.scalar_type())));
      n += p.numel();
    }
    group_offsets_.push_back(group_offsets_.back() + n);
  }
  torch::NoGradGuard no_grad;
  leaf_ = torch::empty({group_offsets_.back()});
  gradient_ = torch::zeros({group_offsets_.back()});
  std::int64_t offset = 0;
  for (const auto& group : groups)
    for (const auto& parameter : group) {
      torch::Tensor p = parameter;  // shares the TensorImpl the module holds
      const std::int64_t n = p.numel();
      torch::Tensor data = leaf_.narrow(0, offset, n).view(p.sizes());
      data.copy_(p);
      p.set_data(data);
      p.mutable_grad() = gradient_.narrow(0, offset, n).view(p.sizes());
      offset += n;
    }
  leaf_.requires_grad_(true);
  leaf_.mutable_grad() = gradient_;
}

torch::Tensor FlatParameters::groups(std::size_t first, std::size_t last) const {
  if (first > last || last + 1 >= group_offsets_.size())
    throw std::invalid_argument(fmt::format("flat parameters: groups [{}, {}] of {}", first, last,
                                            group_offsets_.size() - 1));
  const std::int64_t begin = group_offsets_[first];
  return leaf_.detach().narrow(0, begin, group_offsets_[last + 1] - begin);
}

void FlatParameters::zero_grad() {
  gradient_.zero_();
}

}  // namespace ssmc::drl
