#include "ssmc/drl/tanh_gaussian.hpp"

#include <cmath>
#include <numbers>

namespace ssmc::drl {

torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                     const torch::Tensor& log_std) {
  const double half_log_two_pi = 0.5 * std::log(2.0 * std::numbers::pi);
  const torch::Tensor z = (u - mean) * torch::exp(-log_std);
  const torch::Tensor gaussian = -0.5 * z * z - log_std - half_log_two_pi;
  // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)), stable for large |u|.
  const torch::Tensor log_jacobian =
      2.0 * (std::numbers::ln2 - u - torch::nn::functional::softplus(-2.0 * u));
  return (gaussian - log_jacobian).sum(-1, /*keepdim=*/true);
}

TanhGaussianSample tanh_gaussian_sample(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        const torch::Tensor& noise) {
  const torch::Tensor u = torch::addcmul(mean, torch::exp(log_std), noise);
  // The same sum as tanh_gaussian_log_prob, with (u - mean) / sigma written as the noise it is:
  // sum [-noise^2 / 2 - log(2 pi) / 2 - 2 log 2 - log_std + 2 (u + softplus(-2u))]. Fewer
  // operations, and the gradient is the same (that of z = noise is zero either way).
  const torch::Tensor constant = noise.square().mul_(-0.5).sub_(
      0.5 * std::log(2.0 * std::numbers::pi) + 2.0 * std::numbers::ln2);
  const torch::Tensor log_prob =
      torch::add(constant - log_std, u + torch::nn::functional::softplus(-2.0 * u), 2.0)
          .sum(-1, /*keepdim=*/true);
  return {torch::tanh(u), log_prob};
}

torch::Tensor standard_normal(at::IntArrayRef shape, Rng& rng) {
  torch::Tensor out = torch::empty(shape);
  float* data = out.data_ptr<float>();
  for (std::int64_t i = 0; i < out.numel(); ++i) data[i] = static_cast<float>(rng.normal());
  return out;
}

}  // namespace ssmc::drl
