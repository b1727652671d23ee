// DDPG: a checkpoint round trip and the learning check on Pendulum-v1 (seeded, threshold from
// the issue: mean return >= -250 over 10 evaluation episodes within 20000 environment steps).
#include <filesystem>

#include "pendulum_check.hpp"  // includes Catch, after every LibTorch header
#include "ssmc/drl/ddpg.hpp"

TEST_CASE("DDPG: registered in the agent factory", "[drl][ddpg]") {
  auto agent = ssmc::drl::make_agent(pendulum_check::config("ddpg"), 3, 1, 1);
  CHECK(agent->algorithm() == "ddpg");
  const std::vector<double> observation{1.0, 0.0, 0.0};
  const auto action = agent->act(observation, false);
  REQUIRE(action.size() == 1);
  CHECK(std::abs(action[0]) <= 1.0);
  CHECK(agent->weights() == std::vector<double>{1.0});
  const std::vector<double> bad{0.5};
  CHECK_THROWS_AS(agent->set_weights(bad), std::invalid_argument);
}

TEST_CASE("DDPG: a checkpoint resumes to the same numbers", "[drl][ddpg]") {
  auto config = pendulum_check::config("ddpg");
  config.warmup_steps = 200;
  const auto dir = std::filesystem::temp_directory_path() / "ssmc_test_ddpg_checkpoint";
  pendulum_check::checkpoint_round_trip(config, dir);
}

TEST_CASE("DDPG learns Pendulum-v1: mean return >= -250 within 20000 steps", "[drl][ddpg][slow]") {
  const auto result = pendulum_check::train_and_evaluate(pendulum_check::config("ddpg"), 20000);
  INFO("mean evaluation return " << result.mean_return);
  CHECK(result.mean_return >= -250.0);
}
