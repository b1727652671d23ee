// PPO: the clipped surrogate and the Gaussian log-density on hand cases, a checkpoint round trip,
// and the learning check on Pendulum-v1 (mean return >= -250 within 100000 environment steps).
#include <cmath>
#include <filesystem>
#include <numbers>

#include "pendulum_check.hpp"  // includes Catch, after every LibTorch header
#include "ssmc/drl/ppo.hpp"

using namespace ssmc::drl;

TEST_CASE("PPO: clipped surrogate loss and its gradient on a hand case", "[drl][ppo]") {
  // Ratios (1.5, 0.5, 1.1, 0.7), advantages (1, 1, -1, -1), epsilon 0.2:
  // min(rA, clip(r)A) = (min(1.5, 1.2), min(0.5, 0.8), min(-1.1, -1.1), min(-0.7, -0.8))
  //                   = (1.2, 0.5, -1.1, -0.8), mean -0.05, loss 0.05.
  const auto old_log_prob = torch::tensor({-1.0f, -0.3f, 0.2f, -2.0f}).reshape({4, 1});
  const auto ratio = torch::tensor({1.5f, 0.5f, 1.1f, 0.7f}).reshape({4, 1});
  const auto log_prob = (old_log_prob + torch::log(ratio)).detach().set_requires_grad(true);
  const auto advantage = torch::tensor({1.0f, 1.0f, -1.0f, -1.0f}).reshape({4, 1});
  const auto loss = ppo_clipped_loss(log_prob, old_log_prob, advantage, 0.2);
  CHECK(loss.item<double>() == Approx(0.05).margin(1e-6));
  loss.backward();
  // d loss / d log_prob = -r A / 4 where the unclipped term is the minimum, 0 where clipped.
  const auto g = log_prob.grad();
  CHECK(g[0][0].item<double>() == Approx(0.0).margin(1e-7));
  CHECK(g[1][0].item<double>() == Approx(-0.125).margin(1e-6));
  CHECK(g[2][0].item<double>() == Approx(0.275).margin(1e-6));
  CHECK(g[3][0].item<double>() == Approx(0.0).margin(1e-7));
}

TEST_CASE("PPO: Gaussian log-density matches the closed form", "[drl][ppo]") {
  const auto mean = torch::tensor({0.5f, -1.0f}).reshape({1, 2});
  const auto log_std = torch::tensor({std::log(0.5f), 0.0f});
  const auto sample = torch::tensor({1.0f, 0.0f}).reshape({1, 2});
  // log N(1; 0.5, 0.25) + log N(0; -1, 1) = (-0.5 - log 0.5 - 0.5 log 2pi) + (-0.5 - 0.5 log 2pi).
  const double expected = -1.0 - std::log(0.5) - std::log(2.0 * std::numbers::pi);
  CHECK(gaussian_log_prob(sample, mean, log_std).item<double>() == Approx(expected).epsilon(1e-6));
}

TEST_CASE("PPO: a checkpoint resumes to the same numbers", "[drl][ppo]") {
  auto config = pendulum_check::config("ppo");
  config.ppo.rollout_steps = 256;  // two updates inside the first three episodes
  config.ppo.epochs = 2;
  const auto dir = std::filesystem::temp_directory_path() / "ssmc_test_ppo_checkpoint";
  pendulum_check::checkpoint_round_trip(config, dir);
}

TEST_CASE("PPO learns Pendulum-v1: mean return >= -250 within 100000 steps", "[drl][ppo][slow]") {
  constexpr std::int64_t budget_steps = 100000;
  const auto result =
      pendulum_check::train_and_evaluate(pendulum_check::ppo_config(budget_steps), budget_steps);
  INFO("mean evaluation return " << result.mean_return);
  CHECK(result.mean_return >= -250.0);
}
