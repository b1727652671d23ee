#include <vector>

#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/training_environment.hpp"
#include "ssmc/scenario.hpp"

#include <catch2/catch.hpp>

using namespace ssmc::drl;

namespace {
// The default scenario with its UAV starting at (x, y, z), m.
ssmc::Scenario scenario_with_uav_at(double x_m, double y_m, double z_m) {
  ssmc::Scenario s = ssmc::default_scenario();
  s.uavs[0].random_start = false;
  s.uavs[0].x_m = x_m;
  s.uavs[0].y_m = y_m;
  s.uavs[0].z_m = z_m;
  return s;
}
}  // namespace

TEST_CASE("an ssmc scenario sets the agents' discount and keep_in_region", "[drl][env]") {
  ssmc::Scenario s = ssmc::default_scenario();
  s.reward.discount = 0.97;
  AgentConfig c;
  apply_environment_defaults(c, "ssmc");
  CHECK_FALSE(c.keep_in_region);
  apply_scenario_defaults(c, s);
  CHECK(c.discount == 0.97);
  CHECK(c.keep_in_region);
  apply_override(c, "keep_in_region=false");
  CHECK_FALSE(c.keep_in_region);
  CHECK(config_from_json(config_to_json(c)).keep_in_region == false);
}

TEST_CASE("keep_in_region: a move into the wall is not penalised as leaving the region",
          "[drl][env]") {
  const ssmc::Scenario s = scenario_with_uav_at(75.0, 40.0, 60.0);
  AgentConfig flag_config, keep_config;
  keep_config.keep_in_region = true;
  auto flagged = make_ssmc_training_environment(s, flag_config);
  auto kept = make_ssmc_training_environment(s, keep_config);
  flagged->reset(5);
  kept->reset(5);
  const std::vector<double> north = {1.0, 0.0, 0.0, -1.0};  // 20 m north from 5 m below the wall
  const TrainingStep a = flagged->step(north);
  const TrainingStep b = kept->step(north);
  // Same slot, same draws, the same 5 m move (to 1e-6 m): only the region factor
  // (energy reward x 10 by default) tells them apart.
  CHECK(a.metrics[2] == 1.0);  // a clipped move counts as a violated slot
  CHECK(a.result.reward[1] == Approx(10.0 * b.result.reward[1]).epsilon(1e-6));
  CHECK(a.metrics[1] == Approx(b.metrics[1]).epsilon(1e-6));
}

TEST_CASE("energy_shaping: the agent learns gamma Phi(s') - Phi(s) for the stored energy",
          "[drl][env]") {
  const ssmc::Scenario s = scenario_with_uav_at(40.0, 40.0, 60.0);
  AgentConfig plain;
  plain.discount = 0.9;
  AgentConfig shaped = plain;
  shaped.energy_shaping = true;
  auto a = make_ssmc_training_environment(s, plain);
  auto b = make_ssmc_training_environment(s, shaped);
  a->reset(3);
  b->reset(3);
  const std::vector<double> climb = {0.0, 0.0, 1.0, -1.0};  // 5 m up in one slot of 1 s
  const TrainingStep x = a->step(climb);
  const TrainingStep y = b->step(climb);
  CHECK(x.learning_reward.empty());
  CHECK(y.result.reward == x.result.reward);  // the MDP's reward is untouched
  REQUIRE(y.learning_reward.size() == 2);
  CHECK(y.learning_reward[0] == y.result.reward[0]);
  // Phi(s') = 1/2 m v^2 + m g (z - z_min) = 0.5 * 2 * 5^2 + 2 * 9.81 * (65 - 50) = 319.3 J.
  const double phi_j = 0.5 * 2.0 * 25.0 + 2.0 * 9.81 * 15.0;
  CHECK(y.learning_reward[1] - y.result.reward[1] ==
        Approx(s.reward.energy_scale * (1.0 - 0.9) * phi_j).epsilon(1e-9));
  CHECK(&x.reward_to_learn() == &x.result.reward);
  CHECK(&y.reward_to_learn() == &y.learning_reward);
}
