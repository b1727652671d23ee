#include "ssmc/drl/tanh_gaussian.hpp"

#include <cmath>
#include <numbers>

namespace ssmc::drl {

namespace {
// sum over the last axis of [-z^2 / 2 - log(2 pi) / 2 - log_std - log(1 - tanh(u)^2)] for the
// standardised z = (u - mean) / sigma, the correction written as 2 (u + softplus(-2u) - log 2),
// which is exact and finite for any u.
torch::Tensor log_prob_of_standardised(const torch::Tensor& z, const torch::Tensor& u,
                                       const torch::Tensor& log_std) {
  const double constant = 0.5 * std::log(2.0 * std::numbers::pi) + 2.0 * std::numbers::ln2;
  const torch::Tensor gaussian = z.square().mul_(-0.5).sub_(constant) - log_std;
  return torch::add(gaussian, u + torch::nn::functional::softplus(-2.0 * u), 2.0)
      .sum(-1, /*keepdim=*/true);
}
}  // namespace

torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                     const torch::Tensor& log_std) {
  return log_prob_of_standardised((u - mean) * torch::exp(-log_std), u, log_std);
}

TanhGaussianSample tanh_gaussian_sample(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        const torch::Tensor& noise) {
  const torch::Tensor u = torch::addcmul(mean, torch::exp(log_std), noise);
  // Under the reparameterisation z is the noise itself: fewer operations, the same gradient
  // (that of z is zero either way).
  return {torch::tanh(u), log_prob_of_standardised(noise, u, log_std)};
}

torch::Tensor standard_normal(at::IntArrayRef shape, Rng& rng) {
  torch::Tensor out = torch::empty(shape);
  float* data = out.data_ptr<float>();
  for (std::int64_t i = 0; i < out.numel(); ++i) data[i] = static_cast<float>(rng.normal());
  return out;
}

}  // namespace ssmc::drl
