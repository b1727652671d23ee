#include <vector>

#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/training_environment.hpp"
#include "ssmc/scenario.hpp"

#include <catch2/catch.hpp>

using namespace ssmc::drl;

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
  ssmc::Scenario s = ssmc::default_scenario();
  s.uavs[0].random_start = false;
  s.uavs[0].x_m = 75.0;
  s.uavs[0].y_m = 40.0;
  s.uavs[0].z_m = 60.0;
  auto flagged = make_ssmc_training_environment(s, false);
  auto kept = make_ssmc_training_environment(s, true);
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
