#pragma once
// Weighted-sum scalarisation of vector rewards and vector critics (paper Eq. 19):
// J = sum_m tau_m J_m with tau on the probability simplex.
#include <span>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace ssmc::drl {

// Throws std::invalid_argument unless every entry is finite and >= 0 and they sum to 1 (within
// 1e-9).
void check_weights(std::span<const double> weights, const char* field = "weights");

// The weights an agent of `reward_size` objectives is given (Agent::set_weights): one per
// objective, on the simplex; throws std::invalid_argument naming the agent otherwise.
std::vector<double> agent_weights(std::span<const double> weights, std::size_t reward_size,
                                  const std::string& agent);

double scalarise(std::span<const double> values, std::span<const double> weights);

// values [..., m] times weights [m] (or [..., m] per row) summed over the last axis.
torch::Tensor scalarise(const torch::Tensor& values, const torch::Tensor& weights);

// For two objectives: (tau_1, 1 - tau_1).
std::vector<double> two_objective_weights(double tau_1);

}  // namespace ssmc::drl
