#include "ssmc/drl/soft_update.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ssmc::drl {

namespace {
template <class F>
void for_matching(torch::nn::Module& target, const torch::nn::Module& source, F&& f) {
  auto t = target.named_parameters(true);
  auto s = source.named_parameters(true);
  auto tb = target.named_buffers(true);
  auto sb = source.named_buffers(true);
  if (t.size() != s.size() || tb.size() != sb.size())
    throw std::invalid_argument(
        fmt::format("soft update: target has {} parameters and {} buffers, source {} and {}",
                    t.size(), tb.size(), s.size(), sb.size()));
  torch::NoGradGuard no_grad;
  auto apply = [&](auto& to, auto& from) {
    for (auto& item : to) {
      const torch::Tensor* other = from.find(item.key());
      if (other == nullptr || !other->sizes().equals(item.value().sizes()))
        throw std::invalid_argument("soft update: source has no tensor " + item.key() +
                                    " of the target's shape");
      f(item.value(), *other);
    }
  };
  apply(t, s);
  apply(tb, sb);
}
}  // namespace

void soft_update(const torch::Tensor& target, const torch::Tensor& source, double kappa) {
  if (!(kappa > 0.0 && kappa <= 1.0))
    throw std::invalid_argument(fmt::format("soft update kappa = {}: must lie in (0, 1]", kappa));
  if (!target.sizes().equals(source.sizes()))
    throw std::invalid_argument(fmt::format("soft update: target has {} values, source {}",
                                            target.numel(), source.numel()));
  torch::NoGradGuard no_grad;
  torch::Tensor t = target.detach();
  t.mul_(1.0 - kappa).add_(source, kappa);
}

void hard_update(torch::nn::Module& target, const torch::nn::Module& source) {
  for_matching(target, source,
               [](torch::Tensor& to, const torch::Tensor& from) { to.copy_(from); });
}

}  // namespace ssmc::drl
