#include "ssmc/drl/learning_rate_schedule.hpp"
// Catch last: LibTorch may pull in glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

using namespace ssmc::drl;

TEST_CASE("learning rate falls linearly to its final fraction and stays there",
          "[drl][learning_rate]") {
  CHECK(scheduled_learning_rate(3e-3, 0, 50000, 0.1) == Approx(3e-3));
  CHECK(scheduled_learning_rate(3e-3, 25000, 50000, 0.1) == Approx(3e-3 * 0.55));
  CHECK(scheduled_learning_rate(3e-3, 50000, 50000, 0.1) == Approx(3e-4));
  CHECK(scheduled_learning_rate(3e-3, 90000, 50000, 0.1) == Approx(3e-4));
  CHECK(scheduled_learning_rate(1e-3, 10, 40, 0.0) == Approx(7.5e-4));
  CHECK(scheduled_learning_rate(3e-3, 123456, 0, 0.1) == 3e-3);
  for (std::uint64_t step = 0; step < 60000; step += 1000)
    CHECK(scheduled_learning_rate(3e-3, step + 1000, 50000, 0.1) <=
          scheduled_learning_rate(3e-3, step, 50000, 0.1));
}

TEST_CASE("learning-rate schedule refuses a fraction outside [0, 1] and a negative horizon",
          "[drl][learning_rate]") {
  CHECK_THROWS_WITH(scheduled_learning_rate(1e-3, 0, 100, 1.5),
                    Catch::Contains("learning_rate_final_fraction = 1.5"));
  CHECK_THROWS_WITH(scheduled_learning_rate(1e-3, 0, -1, 0.5),
                    Catch::Contains("learning_rate_decay_steps = -1"));
}

TEST_CASE("the schedule sets each Adam group from its own initial rate", "[drl][learning_rate]") {
  torch::Tensor a = torch::zeros({3}, torch::requires_grad());
  torch::Tensor b = torch::zeros({2}, torch::requires_grad());
  torch::optim::Adam adam(std::vector<torch::Tensor>{a}, torch::optim::AdamOptions(1e-3));
  adam.add_param_group(torch::optim::OptimizerParamGroup({b}));
  const std::vector<double> initial = {1e-3, 4e-3};
  apply_learning_rate_schedule(adam, initial, 500, 1000, 0.0);
  auto lr = [&](std::size_t g) {
    return static_cast<torch::optim::AdamOptions&>(adam.param_groups()[g].options()).lr();
  };
  CHECK(lr(0) == Approx(5e-4));
  CHECK(lr(1) == Approx(2e-3));
  CHECK_THROWS_WITH(set_learning_rates(adam, std::vector<double>{1e-3}),
                    Catch::Contains("1 rates for 2 parameter groups"));
  torch::optim::SGD sgd(std::vector<torch::Tensor>{a}, torch::optim::SGDOptions(0.1));
  CHECK_THROWS_AS(set_learning_rates(sgd, std::vector<double>{0.01}), std::invalid_argument);
}
