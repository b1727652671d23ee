// The two readings of whose rate the jamming enters (docs/model.md, "Two readings of the
// jamming"): as printed, Alice's rate of Eq. 8 counts the UAV's interference; with
// [jamming] alice_cancels she removes the known sequence, and only C6 still sees it.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "ssmc/episode.hpp"
#include "ssmc/link_budget.hpp"
#include "ssmc/realisation.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/uav_power.hpp"

namespace {

// The UAV 60 m above Eve with the power that puts exactly I_0 at her (Eq. 7 with the slot's draw).
ssmc::SlotLinks<double> eve_at_interference_limit(const ssmc::Scenario& s,
                                                  const ssmc::Realisation& r, std::size_t t) {
  const ssmc::LinkConstants c(s);
  const Eigen::Vector3d uav = r.eve_position(0, t) + Eigen::Vector3d(0.0, 0.0, 60.0);
  const double gain =
      c.uav_gain * c.eve_jamming_gain *
      ssmc::u2v_power_gain(s.u2v, (uav - r.eve_position(0, t)).norm(), r.u2v_eve[t - 1][0]);
  return ssmc::evaluate_links<double>(s, c, r, t, {uav}, {c.interference_limit_w / gain});
}

}  // namespace

TEST_CASE(
    "alice_cancels: Eve at exactly I_0 and Alice unjammed give the theoretical optimum in every "
    "slot; as printed the same slot falls below it",
    "[jamming]") {
  ssmc::Scenario cancels = ssmc::default_scenario();
  cancels.jamming.alice_cancels = true;
  const ssmc::Scenario printed = ssmc::default_scenario();
  REQUIRE_FALSE(printed.jamming.alice_cancels);
  const double i0_w = ssmc::LinkConstants(printed).interference_limit_w;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    // Both readings share the realisation: the option changes no draw.
    const ssmc::Realisation r = ssmc::RealisationFactory(cancels).make(seed);
    const ssmc::ReferenceRates reference = ssmc::reference_rates(printed, seed);
    for (std::size_t t = 1; t <= printed.slot_count(); ++t) {
      INFO("seed " << seed << " slot " << t);
      const auto on = eve_at_interference_limit(cancels, r, t);
      const auto off = eve_at_interference_limit(printed, r, t);
      CHECK(on.jamming_eve_w[0] == Approx(i0_w).epsilon(1e-12));
      // C6 still sees the interference at Alice under both readings.
      CHECK(on.jamming_alice_w[0] == off.jamming_alice_w[0]);
      CHECK(on.jamming_alice_w[0] > 0.0);
      CHECK(on.secrecy_bps_hz == Approx(reference.optimal_bps_hz[t - 1]).epsilon(1e-12));
      CHECK(off.secrecy_bps_hz < on.secrecy_bps_hz);
      CHECK(off.rate_eve_bps_hz[0] == on.rate_eve_bps_hz[0]);
    }
  }
}

TEST_CASE("alice_cancels round-trips through TOML and changes the scenario's hash", "[jamming]") {
  const ssmc::Scenario printed = ssmc::default_scenario();
  const ssmc::Scenario cancels = ssmc::parse_scenario("[jamming]\nalice_cancels = true\n");
  CHECK(cancels.jamming.alice_cancels);
  CHECK(ssmc::parse_scenario(ssmc::to_toml(cancels)).jamming.alice_cancels);
  CHECK(ssmc::scenario_hash(cancels) != ssmc::scenario_hash(printed));
  CHECK_THROWS_WITH(ssmc::parse_scenario("[jamming]\nalice_cancels = 1\n"),
                    Catch::Contains("alice_cancels"));
}

TEST_CASE("alice_cancels: greedy jams where it used to switch off, and gains secrecy",
          "[jamming]") {
  ssmc::Scenario cancels = ssmc::default_scenario();
  cancels.jamming.alice_cancels = true;
  const ssmc::Scenario printed = ssmc::default_scenario();
  for (std::uint64_t seed : {1u, 2u}) {
    INFO("seed " << seed);
    const ssmc::EpisodeResult on = ssmc::run_policy_episode(cancels, "greedy", seed);
    const ssmc::EpisodeResult off = ssmc::run_policy_episode(printed, "greedy", seed);
    CHECK(on.f1_secrecy_bps_hz > off.f1_secrecy_bps_hz + 1.0);
    for (const auto& slot : on.slots)
      CHECK_FALSE(ssmc::jammer_off(cancels.uav, slot.uav_power_dbm[0]));
  }
}
