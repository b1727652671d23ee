#pragma once
// Polyak averaging of target networks: target <- kappa * source + (1 - kappa) * target
// (Lillicrap et al. 2016; the paper's kappa = 0.005, Table II).
#include <torch/torch.h>

namespace ssmc::drl {

// On flat parameter tensors (flat_parameters.hpp); the shapes must match and kappa lie in (0, 1]
// (std::invalid_argument).
void soft_update(const torch::Tensor& target, const torch::Tensor& source, double kappa);
// Copies every parameter and buffer; both modules must match in name and shape
// (std::invalid_argument).
void hard_update(torch::nn::Module& target, const torch::nn::Module& source);

}  // namespace ssmc::drl
