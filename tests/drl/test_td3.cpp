// TD3: target policy smoothing and the clipped double-Q target on hand cases, a checkpoint round
// trip, and the learning check on Pendulum-v1 (seeded, threshold from the issue).
#include <filesystem>

#include "pendulum_check.hpp"  // includes Catch, after every LibTorch header
#include "ssmc/drl/td3.hpp"

using namespace ssmc::drl;

TEST_CASE("TD3: target smoothing noise is clipped at 0.5, actions at [-1, 1]", "[drl][td3]") {
  const auto target = torch::tensor({0.9f, -0.2f, 0.0f, -0.95f}).reshape({4, 1});
  const auto normal = torch::tensor({3.0f, -1.0f, -4.0f, 0.1f}).reshape({4, 1});
  // 0.2 * z = (0.6, -0.2, -0.8, 0.02) -> clipped (0.5, -0.2, -0.5, 0.02);
  // sums (1.4, -0.4, -0.5, -0.93) -> clipped to the action box (1.0, -0.4, -0.5, -0.93).
  const auto a = smoothed_target_action(target, normal, 0.2, 0.5);
  REQUIRE(a.sizes() == target.sizes());
  CHECK(a[0][0].item<double>() == Approx(1.0));
  CHECK(a[1][0].item<double>() == Approx(-0.4));
  CHECK(a[2][0].item<double>() == Approx(-0.5));
  CHECK(a[3][0].item<double>() == Approx(-0.93));
}

TEST_CASE("TD3: twin target takes the critic with the smaller scalarised value", "[drl][td3]") {
  // One objective: element-wise min.
  const auto q1 = torch::tensor({1.0f, -2.0f}).reshape({2, 1});
  const auto q2 = torch::tensor({0.5f, 3.0f}).reshape({2, 1});
  const auto one = twin_min_target(q1, q2, torch::tensor({1.0f}));
  CHECK(one[0][0].item<double>() == Approx(0.5));
  CHECK(one[1][0].item<double>() == Approx(-2.0));
  // Two objectives, weights (0.25, 0.75); scalarised q1 = (1, 1.5, 2), q2 = (1.5, 1.75, 0):
  // rows 0 and 1 take q1's whole vector, row 2 takes q2's.
  const auto v1 = torch::tensor({4.0f, 0.0f, 0.0f, 2.0f, 2.0f, 2.0f}).reshape({3, 2});
  const auto v2 = torch::tensor({0.0f, 2.0f, 4.0f, 1.0f, 0.0f, 0.0f}).reshape({3, 2});
  const auto two = twin_min_target(v1, v2, torch::tensor({0.25f, 0.75f}));
  CHECK(torch::equal(two[0], v1[0]));
  CHECK(torch::equal(two[1], v1[1]));
  CHECK(torch::equal(two[2], v2[2]));
}

TEST_CASE("TD3: a checkpoint resumes to the same numbers", "[drl][td3]") {
  auto config = pendulum_check::config("td3");
  config.warmup_steps = 200;
  const auto dir = std::filesystem::temp_directory_path() / "ssmc_test_td3_checkpoint";
  pendulum_check::checkpoint_round_trip(config, dir);
}

TEST_CASE("TD3 learns Pendulum-v1: mean return >= -250 within 20000 steps", "[drl][td3][slow]") {
  const auto result = pendulum_check::train_and_evaluate(pendulum_check::config("td3"), 20000);
  INFO("mean evaluation return " << result.mean_return);
  CHECK(result.mean_return >= -250.0);
}
