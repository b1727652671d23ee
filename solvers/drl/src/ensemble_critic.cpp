#include "ssmc/drl/ensemble_critic.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace ssmc::drl {

EnsembleCriticImpl::EnsembleCriticImpl(std::int64_t members, std::int64_t input_size,
                                       std::vector<std::int64_t> hidden,
                                       std::int64_t objective_count)
    : members_(members) {
  if (members <= 0 || input_size <= 0 || objective_count <= 0)
    throw std::invalid_argument(fmt::format(
        "EnsembleCritic: members = {}, input_size = {}, objective_count = {}: must be > 0", members,
        input_size, objective_count));
  hidden.push_back(objective_count);
  std::int64_t in = input_size;
  torch::NoGradGuard no_grad;
  for (std::size_t k = 0; k < hidden.size(); ++k) {
    if (hidden[k] <= 0)
      throw std::invalid_argument(
          fmt::format("EnsembleCritic: layer {} has size {}: must be > 0", k, hidden[k]));
    const double bound = 1.0 / std::sqrt(static_cast<double>(in));
    weights_.push_back(
        register_parameter("weight" + std::to_string(k),
                           torch::empty({members, in, hidden[k]}).uniform_(-bound, bound)));
    biases_.push_back(register_parameter(
        "bias" + std::to_string(k), torch::empty({members, 1, hidden[k]}).uniform_(-bound, bound)));
    in = hidden[k];
  }
}

torch::Tensor EnsembleCriticImpl::forward(const std::vector<torch::Tensor>& inputs, bool frozen) {
  const torch::Tensor x0 = inputs.size() == 1 ? inputs.front() : torch::cat(inputs, -1);
  torch::Tensor x = x0.unsqueeze(0).expand({members_, x0.size(0), x0.size(1)});
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    const torch::Tensor w = frozen ? weights_[k].detach() : weights_[k];
    const torch::Tensor b = frozen ? biases_[k].detach() : biases_[k];
    x = torch::baddbmm(b, x, w);
    if (k + 1 < weights_.size()) x = torch::relu(x);
  }
  return x;
}

}  // namespace ssmc::drl
