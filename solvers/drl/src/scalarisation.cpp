#include "ssmc/drl/scalarisation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace ssmc::drl {

void check_weights(std::span<const double> weights, const char* field) {
  if (weights.empty()) throw std::invalid_argument(fmt::format("{}: must not be empty", field));
  double sum = 0.0;
  for (std::size_t m = 0; m < weights.size(); ++m) {
    if (!std::isfinite(weights[m]) || weights[m] < 0.0)
      throw std::invalid_argument(
          fmt::format("{}[{}] = {}: weights must be finite and >= 0", field, m, weights[m]));
    sum += weights[m];
  }
  if (std::abs(sum - 1.0) > 1e-9)
    throw std::invalid_argument(
        fmt::format("{} = [{}]: weights must sum to 1 (Eq. 19), they sum to {}", field,
                    fmt::join(weights, ", "), sum));
}

double scalarise(std::span<const double> values, std::span<const double> weights) {
  if (values.size() != weights.size())
    throw std::invalid_argument(
        fmt::format("scalarise: {} values but {} weights", values.size(), weights.size()));
  double j = 0.0;
  for (std::size_t m = 0; m < values.size(); ++m) j += weights[m] * values[m];
  return j;
}

torch::Tensor scalarise(const torch::Tensor& values, const torch::Tensor& weights) {
  return (values * weights).sum(-1, /*keepdim=*/true);
}

std::vector<double> agent_weights(std::span<const double> weights, std::size_t reward_size,
                                  const std::string& agent) {
  if (weights.size() != reward_size)
    throw std::invalid_argument(
        fmt::format("{}: {} weights for {} objectives", agent, weights.size(), reward_size));
  check_weights(weights, "weights");
  return {weights.begin(), weights.end()};
}

std::vector<double> two_objective_weights(double tau_1) {
  if (!(tau_1 >= 0.0 && tau_1 <= 1.0))
    throw std::invalid_argument(fmt::format("tau_1 = {}: must lie in [0, 1]", tau_1));
  return {tau_1, 1.0 - tau_1};
}

}  // namespace ssmc::drl
