// The one feasibility rule (feasibility.hpp), the jammer's off state (uav_power.hpp) and the replay
// of decision vectors that every offline point goes through (trajectory_io.hpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "ssmc/episode.hpp"
#include "ssmc/feasibility.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/replay.hpp"
#include "ssmc/trajectory_io.hpp"
#include "ssmc/uav_power.hpp"

using ssmc::EpisodeResult;

namespace {

// An episode of `slots` clean slots.
EpisodeResult clean_episode(std::size_t slots) {
  EpisodeResult e;
  e.slots.resize(slots);
  for (std::size_t k = 0; k < slots; ++k) e.slots[k].slot = k + 1;
  return e;
}

// Stay at the start with the jammer off in every slot.
std::vector<double> hover_off(const ssmc::Scenario& s, std::uint64_t seed) {
  const ssmc::problem::Ssmcmop mop(s, seed);
  std::vector<double> x = mop.hover_decision();
  for (std::size_t i = 3; i < x.size(); i += 4) x[i] = s.uav.power_min_dbm;
  return x;
}

}  // namespace

TEST_CASE("Feasibility: the C6/C7 share just inside and just outside alpha", "[feasibility]") {
  const ssmc::Scenario s = ssmc::default_scenario();  // alpha 0.05, 40 slots: 2 allowed
  REQUIRE(s.radio.chance_violation_share == 0.05);
  for (const bool c6 : {true, false}) {
    INFO((c6 ? "C6" : "C7"));
    EpisodeResult e = clean_episode(40);
    auto violate = [&](std::size_t k) {
      (c6 ? e.slots[k].c6_violated : e.slots[k].c7_violated) = true;
    };
    violate(3);
    violate(17);
    const ssmc::Feasibility inside = ssmc::episode_feasibility(e, s);
    CHECK(inside.feasible);
    CHECK(inside.violation_share == 0.05);
    violate(30);
    const ssmc::Feasibility outside = ssmc::episode_feasibility(e, s);
    CHECK_FALSE(outside.feasible);
    CHECK(outside.violation_share == Approx(0.075));
    CHECK_THAT(outside.reason, Catch::Contains("C6/C7 violated in 3 of 40 slots"));
  }
  // Both violated in one slot count once.
  EpisodeResult both = clean_episode(40);
  for (std::size_t k : {1u, 2u}) both.slots[k].c6_violated = both.slots[k].c7_violated = true;
  CHECK(ssmc::episode_feasibility(both, s).feasible);
}

TEST_CASE("Feasibility: one slot off the region, over C5 or not flown voids the point",
          "[feasibility]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  CHECK(ssmc::episode_feasibility(clean_episode(40), s).feasible);
  for (int which = 0; which < 3; ++which) {
    INFO(which);
    EpisodeResult e = clean_episode(40);
    if (which == 0) e.slots[39].out_of_region = true;
    if (which == 1) e.slots[0].c5_violated = true;
    if (which == 2) {
      e.unflown_slot.assign(40, false);
      e.unflown_slot[12] = true;
    }
    const ssmc::Feasibility f = ssmc::episode_feasibility(e, s);
    CHECK_FALSE(f.feasible);
    CHECK(f.counts.hard_violation_slots == 1);
    CHECK_THAT(f.reason, Catch::Contains("region, speed, C4 or C5"));
  }
  // alpha = 0 allows no C6/C7 slot; alpha = 1 any.
  ssmc::Scenario strict = s;
  strict.radio.chance_violation_share = 0.0;
  EpisodeResult one = clean_episode(40);
  one.slots[5].c7_violated = true;
  CHECK_FALSE(ssmc::episode_feasibility(one, strict).feasible);
  strict.radio.chance_violation_share = 1.0;
  CHECK(ssmc::episode_feasibility(one, strict).feasible);
  CHECK_THROWS_WITH(ssmc::judge_feasibility({}, 0.05), Catch::Contains("no slots"));
  CHECK_THROWS_WITH(ssmc::judge_feasibility({40, 0, 0}, 1.5),
                    Catch::Contains("chance_violation_share = 1.5"));
}

TEST_CASE("Feasibility pools the slots of several episodes", "[feasibility]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  std::vector<EpisodeResult> episodes(2, clean_episode(40));
  for (std::size_t k : {0u, 1u, 2u}) episodes[0].slots[k].c6_violated = true;  // 3/40 alone
  CHECK_FALSE(ssmc::episode_feasibility(episodes[0], s).feasible);
  const ssmc::Feasibility pooled = ssmc::episodes_feasibility(episodes, s);  // 3/80
  CHECK(pooled.feasible);
  CHECK(pooled.violation_share == Approx(3.0 / 80.0));
}

TEST_CASE("Jammer off: 0 W at the floor of the power scale, exact dBm above it", "[power]") {
  ssmc::UavParameters uav;
  CHECK(uav.power_min_dbm == -40.0);
  CHECK(ssmc::uav_transmit_power_w(uav, uav.power_min_dbm) == 0.0);
  CHECK(ssmc::uav_transmit_power_w(uav, 20.0) == Approx(0.1).epsilon(1e-12));
  CHECK(ssmc::uav_transmit_power_w(uav, -39.0) == Approx(ssmc::units::dbm_to_watt(-39.0)));
  uav.power_off_at_min = false;  // an always-on jammer transmits P_min
  CHECK(ssmc::uav_transmit_power_w(uav, uav.power_min_dbm) == Approx(1e-7).epsilon(1e-12));
}

TEST_CASE(
    "Seeds 1-50: hovering at the start with the jammer off is feasible and has exactly "
    "the non-UAV rate in every slot",
    "[feasibility][power]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    INFO("seed " << seed);
    const EpisodeResult e = ssmc::replay_decision(s, seed, hover_off(s, seed), "hover-off");
    const ssmc::Feasibility f = ssmc::episode_feasibility(e, s);
    CHECK(f.feasible);
    CHECK(f.counts.chance_violation_slots == 0);
    const ssmc::ReferenceRates reference = ssmc::reference_rates(s, seed);
    for (const auto& slot : e.slots) {
      CHECK(slot.secrecy_rate_bps_hz == reference.non_uav_bps_hz.at(slot.slot - 1));
      CHECK(slot.uav_power_dbm[0] == s.uav.power_min_dbm);
      CHECK(std::isinf(slot.interference_alice_dbm[0]));
    }
    // The SSMCMOP of the realisation agrees: every constraint holds at this decision.
    const ssmc::problem::Problem p(ssmc::problem::Ssmcmop(s, seed));
    CHECK(p.constraint_violation(hover_off(s, seed)) == 0.0);
  }
}

TEST_CASE("A decision replayed in the environment reproduces the environment's own episode",
          "[feasibility][replay]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  for (const char* policy : {"greedy", "hover"}) {
    for (std::uint64_t seed : {2u, 9u}) {
      INFO(policy << " seed " << seed);
      const EpisodeResult played = ssmc::run_policy_episode(s, policy, seed);
      const EpisodeResult replayed = ssmc::replay_decision(s, seed, played.decision_vector, policy);
      REQUIRE(replayed.slots.size() == played.slots.size());
      CHECK(replayed.f1_secrecy_bps_hz == Approx(played.f1_secrecy_bps_hz).epsilon(1e-12));
      CHECK(replayed.f2_energy_j == Approx(played.f2_energy_j).epsilon(1e-12));
      CHECK(replayed.c6_violations == played.c6_violations);
      CHECK(replayed.c7_violations == played.c7_violations);
      CHECK(replayed.out_of_region_slots == played.out_of_region_slots);
      for (std::size_t k = 0; k < played.slots.size(); ++k) {
        CHECK_FALSE(replayed.unflown_slot[k]);
        CHECK((replayed.slots[k].uav_position[0] - played.slots[k].uav_position[0]).norm() < 1e-9);
        CHECK(replayed.slots[k].uav_power_dbm[0] ==
              Approx(played.slots[k].uav_power_dbm[0]).margin(1e-9));
      }
      CHECK(ssmc::episode_feasibility(replayed, s).feasible ==
            ssmc::episode_feasibility(played, s).feasible);
    }
  }
  // A move beyond the speed limit cannot be flown: the slot is flagged and the point voided.
  std::vector<double> x = hover_off(s, 4);
  x[4 * 10] += 60.0;  // slot 11 jumps 60 m north
  const EpisodeResult jump = ssmc::replay_decision(s, 4, x, "jump");
  CHECK(jump.unflown_slot[10]);
  CHECK_FALSE(ssmc::episode_feasibility(jump, s).feasible);
}

TEST_CASE("Greedy switches its jammer off where jamming costs Alice more than Eve",
          "[power][policy]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  std::size_t off = 0, slots = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const EpisodeResult e = ssmc::run_policy_episode(s, "greedy", seed);
    const ssmc::ReferenceRates reference = ssmc::reference_rates(s, seed);
    for (const auto& slot : e.slots) {
      ++slots;
      if (!ssmc::jammer_off(s.uav, slot.uav_power_dbm[0])) continue;
      ++off;
      CHECK(slot.secrecy_rate_bps_hz == reference.non_uav_bps_hz.at(slot.slot - 1));
    }
    // Greedy must still beat the non-UAV approach on the mean.
    CHECK(e.f1_secrecy_bps_hz >= reference.non_uav_mean_bps_hz);
  }
  INFO(off << " of " << slots << " slots off");
  CHECK(off < slots);
}
