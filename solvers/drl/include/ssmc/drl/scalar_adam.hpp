#pragma once
// Adam (Kingma & Ba 2015) for one scalar parameter, in double: the update of SAC's entropy
// temperature log(alpha). The same arithmetic as torch::optim::Adam without weight decay or
// AMSGrad, with none of its per-step tensor operations.
#include <cmath>
#include <cstdint>

namespace ssmc::drl {

struct ScalarAdam {
  double learning_rate = 1e-3;
  double beta1 = 0.9, beta2 = 0.999, epsilon = 1e-8;
  double first_moment = 0.0, second_moment = 0.0;
  std::int64_t steps = 0;

  // One descent step of `parameter` along `gradient`.
  void step(double& parameter, double gradient) {
    ++steps;
    first_moment = beta1 * first_moment + (1.0 - beta1) * gradient;
    second_moment = beta2 * second_moment + (1.0 - beta2) * gradient * gradient;
    const double bias_correction1 = 1.0 - std::pow(beta1, double(steps));
    const double bias_correction2 = 1.0 - std::pow(beta2, double(steps));
    const double denominator = std::sqrt(second_moment) / std::sqrt(bias_correction2) + epsilon;
    parameter -= learning_rate / bias_correction1 * first_moment / denominator;
  }
};

}  // namespace ssmc::drl
