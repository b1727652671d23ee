#include <catch2/catch.hpp>
#include <cmath>

#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/episode.hpp"
#include "ssmc/policies.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/trajectory_io.hpp"
#include "ssmc/uav_energy.hpp"

using ssmc::env::SsmcEnv;

namespace {
std::vector<double> random_action(ssmc::Rng& rng, std::size_t n) {
  std::vector<double> a(n);
  for (double& x : a) x = rng.uniform(-1.0, 1.0);
  return a;
}
// The default scenario with the UAV starting at (75, 40, 68) m, near the north edge and the
// ceiling.
ssmc::Scenario near_the_edge() {
  ssmc::Scenario s = ssmc::default_scenario();
  s.uavs[0].random_start = false;
  s.uavs[0].x_m = 75.0;
  s.uavs[0].y_m = 40.0;
  s.uavs[0].z_m = 68.0;
  return s;
}
}  // namespace

TEST_CASE("environment: same seed, same episode, bit for bit", "[env]") {
  SsmcEnv a(ssmc::default_scenario()), b(ssmc::default_scenario());
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    const auto oa = a.reset(seed), ob = b.reset(seed);
    REQUIRE(oa == ob);
    ssmc::Rng ra(seed), rb(seed);
    for (int t = 0; t < 40; ++t) {
      const auto sa = a.step(random_action(ra, a.action_size()));
      const auto sb = b.step(random_action(rb, b.action_size()));
      REQUIRE(sa.observation == sb.observation);
      REQUIRE(sa.reward == sb.reward);
      REQUIRE(sa.info.secrecy_rate_bps_hz == sb.info.secrecy_rate_bps_hz);
    }
  }
  // Another seed, another episode.
  CHECK(a.reset(1) != a.reset(2));
}

TEST_CASE("environment: sizes, episode length and refusal of bad actions", "[env]") {
  SsmcEnv env(ssmc::default_scenario());
  CHECK(env.observation_size() == 34);  // Eq. 16: 12 + 12 + 1 + 3 + 3, plus the UAV velocity 3
  CHECK(env.action_size() == 4);
  CHECK(env.reward_size() == 2);
  CHECK_THROWS_WITH(env.step(std::vector<double>{0, 0, 0, 0}), Catch::Contains("reset"));
  CHECK(env.reset(4).size() == env.observation_size());
  CHECK_THROWS_WITH(env.step(std::vector<double>{0, 0, 0}), Catch::Contains("3 entries"));
  CHECK_THROWS_WITH(env.step(std::vector<double>{0, NAN, 0, 0}), Catch::Contains("action[1]"));
  std::size_t steps = 0;
  bool done = false;
  while (!done) {
    const auto s = env.step(std::vector<double>{0.1, -0.2, 0.0, 0.0});
    done = s.done();
    ++steps;
    CHECK(s.truncated == (steps == 40));
    CHECK_FALSE(s.terminated);
  }
  CHECK(steps == 40);
  CHECK_THROWS_WITH(env.step(std::vector<double>{0, 0, 0, 0}), Catch::Contains("ended"));
}

TEST_CASE("environment: moves out of the region are clipped and flagged", "[env]") {
  ssmc::Scenario s = near_the_edge();
  SsmcEnv env(s);
  env.reset(1);
  const auto step = env.step(std::vector<double>{1.0, 0.0, 1.0, 0.0});  // +20 m north, +5 m up
  CHECK(step.info.out_of_region);
  CHECK(step.info.uav_out_of_region[0]);
  CHECK(step.info.uav_position[0].x() == 80.0);
  CHECK(step.info.uav_position[0].z() == 70.0);
  CHECK(step.info.uav_position[0].y() == 40.0);
  const auto inside = env.step(std::vector<double>{-0.5, 0.0, 0.0, 0.0});
  CHECK_FALSE(inside.info.out_of_region);
  CHECK(inside.info.uav_position[0].x() == Approx(70.0));
}

TEST_CASE("environment: keep_in_region shortens only the moves that would leave the region",
          "[env]") {
  SsmcEnv env(near_the_edge());
  CHECK_THROWS_WITH(env.keep_in_region(std::vector<double>(4, 0.0)),
                    Catch::Contains("call reset(seed) first"));
  env.reset(1);
  // +20 m north and +5 m up from (75, 40, 68): ends on the walls x = 80 and z = 70, unflagged.
  const std::vector<double> out_north = {1.0, 0.0, 1.0, 0.3};
  const auto projected = env.keep_in_region(out_north);
  CHECK(projected[0] == Approx(0.25).margin(1e-6));
  CHECK(projected[1] == 0.0);
  CHECK(projected[2] == Approx(0.4).margin(1e-6));
  CHECK(projected[3] == 0.3);
  const auto step = env.step(projected);
  CHECK_FALSE(step.info.out_of_region);
  CHECK(step.info.uav_position[0].x() == Approx(80.0).margin(1e-5));
  CHECK(step.info.uav_position[0].x() < 80.0);
  CHECK(step.info.uav_position[0].z() == Approx(70.0).margin(1e-5));
  const std::vector<double> inward = {-0.5, 0.2, -0.4, -1.0};
  CHECK(env.keep_in_region(inward) == inward);
  CHECK_THROWS_WITH(env.keep_in_region(std::vector<double>{0.0, 0.0}),
                    Catch::Contains("expected 4 per UAV"));
  CHECK_THROWS_WITH(env.keep_in_region(std::vector<double>{0.0, std::nan(""), 0.0, 0.0}),
                    Catch::Contains("SsmcEnv::keep_in_region: action[1] is not finite"));

  // From anywhere, with any action, the projected move is never clipped or flagged, and never
  // longer than the requested one on any axis.
  ssmc::Rng rng(7);
  for (std::uint64_t seed : {2u, 3u}) {
    env.reset(seed);
    for (int t = 0; t < 40; ++t) {
      std::vector<double> a = random_action(rng, env.action_size());
      for (int k = 0; k < 3; ++k) a[k] *= 3.0;  // most moves aim far outside
      const Eigen::Vector3d before = env.uav_position()[0];
      const auto p = env.keep_in_region(a);
      const Eigen::Vector3d requested = env.decode(a).displacement_m;
      const auto s = env.step(p);
      REQUIRE_FALSE(s.info.out_of_region);
      const Eigen::Vector3d moved = s.info.uav_position[0] - before;
      for (int k = 0; k < 3; ++k) REQUIRE(std::abs(moved(k)) <= std::abs(requested(k)) + 1e-5);
    }
  }
}

TEST_CASE("environment: region penalties graded by the overshoot, or in full at ramp 0", "[env]") {
  ssmc::Scenario s = near_the_edge();
  ssmc::Scenario free = s;
  free.reward.out_of_region_secrecy_factor = free.reward.out_of_region_energy_factor = 1.0;
  // +20 m north from x 75 overshoots by 15 m of 20, +5 m up from z 68 by 3 m of 5: 0.75.
  const std::vector<double> push{1.0, 0.0, 1.0, 0.0};
  for (const double ramp : {1.0, 0.5, 0.0}) {
    s.reward.out_of_region_ramp = ramp;
    SsmcEnv env(s), reference(free);
    env.reset(1);
    reference.reset(1);
    const auto step = env.step(push);
    const auto unpenalised = reference.step(push);
    const double severity = ramp == 1.0 ? 0.75 : 1.0;
    CHECK(step.info.out_of_region_severity == Approx(severity));
    CHECK(step.reward[0] == Approx(unpenalised.reward[0] * (1.0 - 0.9 * severity)));
    CHECK(step.reward[1] == Approx(unpenalised.reward[1] * (1.0 + 9.0 * severity)));
  }
  // A small push: 1 m over the north edge from x 79 (0.05 of the 20 m move).
  CHECK(ssmc::default_scenario().reward.out_of_region_ramp == 0.0);  // docs/model.md's flag
  s.reward.out_of_region_ramp = 1.0;
  s.uavs[0].x_m = 79.0;
  SsmcEnv env(s);
  env.reset(1);
  const auto step = env.step(std::vector<double>{0.1, 0.0, 0.0, 0.0});
  CHECK(step.info.out_of_region);
  CHECK(step.info.out_of_region_severity == Approx(0.05));
}

TEST_CASE("environment: the action's displacement stays within the speed limits", "[env]") {
  SsmcEnv env(ssmc::default_scenario());
  ssmc::Rng rng(8);
  for (int k = 0; k < 200; ++k) {
    const auto c = env.decode(random_action(rng, 4));
    CHECK(std::hypot(c.displacement_m.x(), c.displacement_m.y()) <= 20.0 + 1e-12);
    CHECK(std::abs(c.displacement_m.z()) <= 5.0 + 1e-12);
    CHECK(c.power_dbm >= -40.0);  // the floor P_min, which means off
    CHECK(c.power_dbm <= 20.0);
  }
  // The bottom of the action's power axis is the jammer switched off, exactly.
  CHECK(env.decode(std::vector<double>{0.0, 0.0, 0.0, -1.0}).power_dbm == -40.0);
  ssmc::env::UavCommand c{{3.0, -4.0, 1.0}, 7.0};
  const auto a = env.encode(c);
  const auto back = env.decode(a);
  CHECK(back.displacement_m.x() == Approx(3.0));
  CHECK(back.displacement_m.y() == Approx(-4.0));
  CHECK(back.power_dbm == Approx(7.0));
}

TEST_CASE("a constraint violation never raises the reward", "[env][reward]") {
  // Compare each step with a copy of the scenario whose penalties are switched off: the penalised
  // reward is never above the unpenalised one, in either entry, whatever the sign of E_U.
  ssmc::Scenario penalised = ssmc::default_scenario();
  ssmc::Scenario free = penalised;
  free.reward.c6_penalty = free.reward.c7_penalty = 1.0;
  free.reward.out_of_region_secrecy_factor = free.reward.out_of_region_energy_factor = 1.0;
  SsmcEnv a(penalised), b(free);
  std::size_t violations = 0, negative_energy = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    a.reset(seed);
    b.reset(seed);
    ssmc::Rng rng(seed, "test");
    for (int t = 0; t < 40; ++t) {
      const auto action = random_action(rng, 4);
      const auto sa = a.step(action), sb = b.step(action);
      REQUIRE(sa.reward[0] <= sb.reward[0]);
      REQUIRE(sa.reward[1] <= sb.reward[1]);
      const bool violated = sa.info.c6_violated || sa.info.c7_violated || sa.info.out_of_region;
      violations += violated;
      negative_energy += sa.info.energy_j < 0.0 && violated;
      if (violated && sa.info.secrecy_rate_bps_hz > 0.0) REQUIRE(sa.reward[0] < sb.reward[0]);
      if (violated && sa.info.energy_j != 0.0) REQUIRE(sa.reward[1] < sb.reward[1]);
    }
  }
  CHECK(violations > 100);  // the check above was exercised
  CHECK(negative_energy > 0);
}

TEST_CASE("paper-literal reward reproduces Eq. 18 as printed", "[env][reward]") {
  ssmc::Scenario s = ssmc::default_scenario();
  s.reward.paper_literal = true;
  SsmcEnv env(s);
  env.reset(3);
  ssmc::Rng rng(3);
  for (int t = 0; t < 40; ++t) {
    const auto st = env.step(random_action(rng, 4));
    const auto& i = st.info;
    const double wc = (i.c6_violated ? 0.1 : 1.0) * (i.c7_violated ? 0.1 : 1.0);
    const double k1 = i.out_of_region ? 0.1 : 1.0, k2 = i.out_of_region ? 10.0 : 1.0;
    CHECK(st.reward[0] == Approx(0.1 * wc * k1 * i.secrecy_rate_bps_hz));
    CHECK(st.reward[1] == Approx(-wc * k2 * i.energy_j / 170.0));
  }
}

TEST_CASE("per-slot energies sum to Eq. 12", "[env][energy]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  const auto e = ssmc::run_policy_episode(s, "random", 17);
  double sum = 0.0, propulsion = 0.0;
  for (const auto& slot : e.slots) {
    sum += slot.energy_j;
    propulsion +=
        ssmc::propulsion_power_w(s.propulsion, slot.uav_horizontal_speed_mps[0]) * s.time.slot_s;
  }
  const auto& last = e.slots.back();
  const double vf = std::hypot(last.uav_horizontal_speed_mps[0], last.uav_vertical_speed_mps[0]);
  ssmc::env::SsmcEnv env(s);
  env.reset(17);
  const double z0 = env.uav_position()[0].z();
  const double eq12 = propulsion + 0.5 * s.uav.mass_kg * vf * vf +
                      s.uav.mass_kg * s.uav.gravity_mps2 * (last.uav_position[0].z() - z0);
  CHECK(sum == Approx(eq12).epsilon(1e-12));
  CHECK(e.f2_energy_j == Approx(sum / 40.0));
}

TEST_CASE("scripted policies: hover stays, greedy beats random on penalised secrecy", "[policy]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  const auto hover = ssmc::run_policy_episode(s, "hover", 5);
  for (const auto& slot : hover.slots) {
    CHECK(slot.uav_horizontal_speed_mps[0] == Approx(0.0).margin(1e-9));
    CHECK(slot.energy_j == Approx(168.4842).margin(1e-3));
  }
  double greedy_r1 = 0.0, random_r1 = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    greedy_r1 += ssmc::run_policy_episode(s, "greedy", seed).reward_sum[0];
    random_r1 += ssmc::run_policy_episode(s, "random", seed).reward_sum[0];
  }
  CHECK(greedy_r1 > random_r1);
  CHECK_THROWS_WITH(ssmc::make_policy("teleport"),
                    Catch::Contains("teleport") && Catch::Contains("hover, greedy, random"));
}

TEST_CASE("reference rates: optimum above every policy, non-UAV below", "[reference]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto ref = ssmc::reference_rates(s, seed);
    const auto greedy = ssmc::run_policy_episode(s, "greedy", seed);
    REQUIRE(ref.optimal_bps_hz.size() == 40);
    for (std::size_t t = 0; t < 40; ++t) {
      CHECK(ref.optimal_bps_hz[t] >= greedy.slots[t].secrecy_rate_bps_hz);
      CHECK(ref.optimal_bps_hz[t] >= ref.non_uav_bps_hz[t]);
    }
    CHECK(greedy.f1_secrecy_bps_hz > ref.non_uav_mean_bps_hz);
  }
}

TEST_CASE("trajectory.csv has one row per slot and the documented columns", "[io]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  const auto e = ssmc::run_policy_episode(s, "greedy", 2);
  const std::string csv = ssmc::trajectory_csv(e, ssmc::reference_rates(s, 2));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 41);
  for (const char* col :
       {"uav0_x_m", "alice0_x_m", "eve0_y_m", "satellite_elevation_deg", "distance_uav0_eve0_m",
        "uav0_power_dbm", "rate_alice0_bps_hz", "rate_eve0_bps_hz", "secrecy_rate_bps_hz",
        "energy_j", "c6_margin_alice0_db", "c7_margin_eve0_db", "out_of_region"})
    CHECK(csv.find(col) != std::string::npos);
}

TEST_CASE("environment: the UAV velocity in the state is the last slot's displacement / dt",
          "[env]") {
  ssmc::Scenario literal = ssmc::default_scenario();
  literal.state.uav_velocity = false;
  CHECK(SsmcEnv(literal).observation_size() == 31);  // Eq. 16 exactly

  const ssmc::Scenario s = ssmc::default_scenario();
  SsmcEnv env(s);
  const auto first = env.reset(3);
  // UAV block: power, x, y, z, v_x, v_y, v_z after the 24 vessel entries; zero at the start.
  CHECK(first[28] == 0.0);
  CHECK(first[29] == 0.0);
  CHECK(first[30] == 0.0);
  const Eigen::Vector3d before = env.uav_position().front();
  const auto step = env.step(std::vector<double>{0.1, -0.05, 0.2, 0.0});
  REQUIRE_FALSE(step.info.out_of_region);
  const Eigen::Vector3d v = (env.uav_position().front() - before) / s.time.slot_s;
  CHECK(step.observation[28] == Approx(v.x() / s.uav.max_horizontal_speed_mps));
  CHECK(step.observation[29] == Approx(v.y() / s.uav.max_horizontal_speed_mps));
  CHECK(step.observation[30] == Approx(v.z() / s.uav.max_vertical_speed_mps));
  CHECK(step.observation[28] == Approx(0.1));  // 2 m of the 20 m a slot allows
}

TEST_CASE("environment: a NaN in a step is an error naming the slot and the quantity", "[env]") {
  // validate() refuses every scenario known to produce a NaN, so the test edits the environment's
  // own copy after construction to stand for such a bug (the copy is a non-const member of the
  // environment, so writing through the const reference is defined).
  auto scenario_of = [](SsmcEnv& env) -> ssmc::Scenario& {
    return const_cast<ssmc::Scenario&>(env.scenario());
  };
  const std::vector<double> hover{0.0, 0.0, 0.0, 1.0};  // no move, full power
  {
    SsmcEnv env(ssmc::default_scenario());
    env.reset(1);
    CHECK_NOTHROW(env.step(hover));
    scenario_of(env).uav.mass_kg = 1e308;  // m g dz = inf x 0 in Eq. 12
    CHECK_THROWS_AS(env.step(hover), std::runtime_error);
    env.reset(1);
    CHECK_THROWS_WITH(env.step(hover), "SsmcEnv::step: slot 1: UAV energy (J) is NaN");
  }
  {
    SsmcEnv env(ssmc::default_scenario());
    env.reset(1);
    env.step(hover);
    scenario_of(env).u2v.path_loss_exponent = 1e6;  // d_c^W = inf times d^-W = 0 in Eq. 7
    CHECK_THROWS_WITH(env.step(hover), "SsmcEnv::step: slot 2: Alice rate (bit/s/Hz) is NaN");
  }
}
