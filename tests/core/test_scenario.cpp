#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "ssmc/orbit.hpp"
#include "ssmc/scenario.hpp"

using ssmc::ScenarioError;

namespace {
std::string error_of(const std::string& toml) {
  try {
    ssmc::parse_scenario(toml, "test.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("default scenario: Table II values, and the commented defaults round-trip",
          "[scenario]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  CHECK(s.satellites.at(0).altitude_m == 900e3);
  CHECK(s.satellites.at(0).inclination_deg == 80.0);
  CHECK(s.satellites.at(0).raan_deg == 70.0);
  CHECK(s.radio.noise_dbm == -107.0);
  CHECK(s.radio.interference_limit_dbm == -74.0);
  CHECK(s.u2v.reference_distance_m == 2600.0);
  CHECK(s.uav.energy_budget_j == 500.0);
  CHECK(s.slot_count() == 40);
  CHECK(s.alices.at(0).start_x_m == 20.0);
  CHECK(s.eves.at(0).start_y_m == 25.0);
  REQUIRE_NOTHROW(ssmc::validate(s));
  const ssmc::Scenario back = ssmc::parse_scenario(ssmc::to_toml(s, true));
  CHECK(ssmc::scenario_hash(back) == ssmc::scenario_hash(s));
  CHECK(ssmc::to_toml(back, false) == ssmc::to_toml(s, false));
}

TEST_CASE("scenario overrides: missing keys keep defaults, arrays set the counts", "[scenario]") {
  const ssmc::Scenario s = ssmc::parse_scenario(R"(
name = "two-eves"
[radio]
interference_limit_dbm = -80
[[eve]]
start_x_m = 55
start_y_m = 25
route_x_m = [55]
route_y_m = [75]
[[eve]]
start_x_m = 10
start_y_m = 10
route_x_m = [70]
route_y_m = [10]
[[uav]]
[[uav]]
random_start = false
x_m = 10
y_m = 10
z_m = 60
)");
  CHECK(s.name == "two-eves");
  CHECK(s.radio.interference_limit_dbm == -80.0);
  CHECK(s.radio.noise_dbm == -107.0);
  CHECK(s.eves.size() == 2);
  CHECK(s.uavs.size() == 2);
  CHECK(s.uavs[1].x_m == 10.0);
  CHECK(s.alices.size() == 1);
  CHECK(ssmc::scenario_hash(s) != ssmc::scenario_hash(ssmc::default_scenario()));
}

TEST_CASE("bad scenarios are refused with the key, the value and the rule", "[scenario]") {
  using Catch::Contains;
  SECTION("unknown key") {
    const auto e = error_of("[radio]\nnoise_dbmm = -100\n");
    CHECK_THAT(e, Contains("radio.noise_dbmm") && Contains("unknown key") && Contains("line 2"));
  }
  SECTION("unknown section") {
    CHECK_THAT(error_of("[radios]\nnoise_dbm = 1\n"),
               Contains("radios") && Contains("unknown section"));
  }
  SECTION("wrong type") {
    CHECK_THAT(error_of("[uav_model]\npower_max_dbm = \"twenty\"\n"),
               Contains("uav_model.power_max_dbm") && Contains("expected a number") &&
                   Contains("a string"));
    CHECK_THAT(error_of("[earth]\nrotation = 1\n"),
               Contains("earth.rotation") && Contains("true or false"));
  }
  SECTION("negative altitude") {
    CHECK_THAT(error_of("[region]\nz_min_m = -5\n"),
               Contains("region.z_min_m = -5") && Contains("[1, 10000]"));
    CHECK_THAT(error_of("[[satellite]]\naltitude_m = -900000\n"),
               Contains("satellite[0].altitude_m = -900000") && Contains("[100000, 100000000]"));
  }
  SECTION("a hull that cannot float at its draft") {
    // 80 kg in 1025 kg/m^3 displaces 0.078 m^3; 2 x 0.03 x 0.195 m holds 0.0117 m^3.
    const auto e = error_of("[vessel_model]\nbeam = 0.03\n");
    CHECK_THAT(e, Contains("vessel_model.mass = 80") && Contains("water_density = 1025") &&
                      Contains("beam") && Contains("block coefficient above 1"));
    CHECK_THAT(error_of("[vessel_model]\nwater_density = 100\n"),
               Contains("vessel_model.water_density = 100") && Contains("cannot float"));
    CHECK(error_of("[vessel_model]\nbeam = 0.25\n") == "no error");  // C_b = 0.80
  }
  SECTION("z_min > z_max") {
    CHECK_THAT(error_of("[region]\nz_min_m = 80\nz_max_m = 60\n"),
               Contains("z_min_m = 80") && Contains("z_max_m = 60") && Contains("<="));
  }
  SECTION("P_min > P_max") {
    CHECK_THAT(error_of("[uav_model]\npower_min_dbm = 25\n"), Contains("power_min_dbm = 25") &&
                                                                  Contains("power_max_dbm = 20") &&
                                                                  Contains("P_min"));
  }
  SECTION("a satellite never visible above the minimum elevation") {
    CHECK_THAT(
        error_of("[orbit]\nauto_epoch = false\ngreenwich_angle_deg = 180\n"),
        Contains("satellite[0]") && Contains("never above") && Contains("min_elevation_deg = 30"));
    CHECK_THAT(error_of("[orbit]\nmin_elevation_deg = 89\n[[satellite]]\naltitude_m = 300000\n"
                        "inclination_deg = 10\n"),
               Contains("never above"));
  }
  SECTION("route lengths") {
    CHECK_THAT(error_of("[[alice]]\nroute_x_m = [1, 2]\nroute_y_m = [1]\n"),
               Contains("alice[0].route_x_m has 2 waypoints") && Contains("route_y_m has 1"));
  }
  SECTION("not TOML") {
    CHECK_THAT(error_of("[radio\nnoise_dbm = 1\n"),
               Contains("not valid TOML") && Contains("line 1"));
  }
  SECTION("out of range") {
    CHECK_THAT(error_of("[reward]\nc6_penalty = 2\n"),
               Contains("reward.c6_penalty = 2") && Contains("[0, 1]"));
    CHECK_THAT(error_of("[time]\nslot_count = 0\n"), Contains("time.slot_count = 0"));
  }
}

TEST_CASE("a missing scenario file is one clear error", "[scenario]") {
  CHECK_THROWS_WITH(ssmc::load_scenario("/nonexistent/scn.toml"),
                    Catch::Contains("/nonexistent/scn.toml") && Catch::Contains("cannot open"));
}

// A path that is not a readable regular file was read as an empty text, so the defaults: a
// directory, /proc/self/mem (opens, then fails to read), /dev/zero (read for 1 GiB first).
TEST_CASE("a scenario path that is no readable file is refused, naming it and why", "[scenario]") {
  using Catch::Contains;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ssmc-scenario-reader-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  CHECK_THROWS_WITH(ssmc::load_scenario(dir), Contains(dir.string()) &&
                                                  Contains("cannot read the scenario file") &&
                                                  Contains("is a directory"));
  CHECK_THROWS_WITH(ssmc::load_scenario("."), Contains("is a directory"));
  CHECK_THROWS_WITH(ssmc::load_scenario("/proc/self/mem"),
                    Contains("/proc/self/mem: cannot read the scenario file"));
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(
      ssmc::load_scenario("/dev/zero"),
      Contains("/dev/zero: cannot read the scenario file") && Contains("not a regular file"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
  // A regular file one byte over the limit, and one at it (a TOML comment) that reads.
  const auto big = dir / "big.toml";
  {
    std::ofstream out(big, std::ios::binary);
    out << std::string(ssmc::scenario_file_max_bytes, '#');
  }
  CHECK(ssmc::scenario_hash(ssmc::load_scenario(big)) ==
        ssmc::scenario_hash(ssmc::default_scenario()));
  {
    std::ofstream out(big, std::ios::binary | std::ios::app);
    out << '#';
  }
  CHECK_THROWS_WITH(ssmc::load_scenario(big),
                    Contains("cannot read the scenario file") &&
                        Contains("larger than the limit of 4194304 bytes"));
  std::filesystem::remove_all(dir);
}

// Numbers as TOML writes them: every value must fit the field's type, exactly, and be finite; the
// message quotes the value as written.
TEST_CASE("scenario numbers: integers beyond 2^53, overflowing integers and non-finite values",
          "[scenario]") {
  using Catch::Contains;
  // An integer that has no exact double was `bad optional access`.
  CHECK_THAT(error_of("[uav_model]\nmass_kg = 9007199254740993\n"),
             Contains("uav_model.mass_kg = 9007199254740993 (line 2)") && Contains("2^53"));
  CHECK_THAT(error_of("[[alice]]\nroute_x_m = [1, -9_007_199_254_740_993]\nroute_y_m = [1, 2]\n"),
             Contains("alice[0].route_x_m[1] = -9_007_199_254_740_993") && Contains("2^53"));
  // 2^53 itself is exact and reaches the range rule.
  CHECK_THAT(error_of("[uav_model]\nmass_kg = 9007199254740992\n"),
             Contains("uav_model.mass_kg = 9007199254740992") && Contains("[0.001, 10000]"));
  // A float on an integer key was cast out of range (1e30 became -9223372036854775808).
  CHECK_THAT(error_of("[time]\nslot_count = 1e30\n"), Contains("time.slot_count = 1e30 (line 2)") &&
                                                          Contains("whole number in [1, 100000]"));
  CHECK_THAT(error_of("[time]\nslot_count = inf\n"),
             Contains("time.slot_count = inf") && Contains("non-finite"));
  CHECK_THAT(error_of("[time]\nslot_count = 4.5\n"),
             Contains("time.slot_count = 4.5") && Contains("expected an integer"));
  CHECK(ssmc::parse_scenario("[time]\nslot_count = 7.0\n").slot_count() == 7);
  CHECK_THAT(error_of("[sea]\nwave_component_count = -1e300\n"),
             Contains("sea.wave_component_count = -1e300") && Contains("[1, 512]"));
  // inf and nan on real keys.
  CHECK_THAT(error_of("[uav_model]\nmass_kg = nan\n"),
             Contains("uav_model.mass_kg = nan (line 2)") && Contains("finite"));
  CHECK_THAT(error_of("[[eve]]\nroute_x_m = [-inf]\nroute_y_m = [0]\n"),
             Contains("eve[0].route_x_m[0] = -inf") && Contains("finite"));
}

TEST_CASE("scenario numbers: the written TOML reads back as the same scenario", "[scenario]") {
  ssmc::Scenario s = ssmc::default_scenario();
  s.route_controller.min_surge_thrust = -0.0;  // "-0" would read back as the integer 0
  s.earth.gravitational_parameter_m3ps2 = 9007199254740994.0;  // an integer beyond 2^53
  const ssmc::Scenario back = ssmc::parse_scenario(ssmc::to_toml(s, false));
  CHECK(std::signbit(back.route_controller.min_surge_thrust));
  CHECK(back.earth.gravitational_parameter_m3ps2 == s.earth.gravitational_parameter_m3ps2);
  CHECK(ssmc::scenario_hash(back) == ssmc::scenario_hash(s));
}

// The reproducers of the reliability issue: each was accepted by `ssmc scenario check` and then
// failed (or ran forever) in the episode.
TEST_CASE("scenario check refuses what an episode cannot run", "[scenario]") {
  using Catch::Contains;
  SECTION("products that overflow: mass_kg = 1e308 gave f2_energy_j = null") {
    CHECK_THAT(error_of("[uav_model]\nmass_kg = 1e308\n"),
               Contains("uav_model.mass_kg = 1e+308") && Contains("[0.001, 10000]"));
    CHECK_THAT(error_of("[uav_model]\npower_max_dbm = 4000\n"),
               Contains("uav_model.power_max_dbm = 4000") && Contains("[-200, 100]"));
  }
  SECTION("a gust step that needs 4e10 samples (std::bad_alloc)") {
    CHECK_THAT(error_of("[sea]\nwind_gust_step_s = 1e-9\n"),
               Contains("sea.wind_gust_step_s = 1e-09") && Contains("gust samples") &&
                   Contains("limit 1e7") && Contains("wind_gust_step_s >= 4e-06"));
    // Without wind there are no gust samples to draw.
    CHECK_NOTHROW(ssmc::parse_scenario("[sea]\nwind_enabled = false\nwind_gust_step_s = 1e-9\n"));
  }
  SECTION("a sub-step that needs 4e8 RK4 steps per vessel (ran for minutes)") {
    CHECK_THAT(error_of("[time]\nvessel_substep_s = 1e-7\n"),
               Contains("time.vessel_substep_s = 1e-07") && Contains("sub-steps per vessel") &&
                   Contains("limit 1e7") && Contains("vessel_substep_s >= 4e-06"));
    // The limit itself: 40 slots of 250 000 sub-steps are 1e7 and accepted.
    CHECK_NOTHROW(ssmc::parse_scenario("[time]\nvessel_substep_s = 4e-6\n"));
    CHECK_THAT(error_of("[time]\nvessel_substep_s = 3.99e-6\n"), Contains("limit 1e7"));
  }
  SECTION("damping the RK4 sub-step cannot integrate (capsized with roll = -nan)") {
    const std::string e = error_of("[vessel_model]\ndamping_yaw = 100001\n");
    CHECK_THAT(e, Contains("vessel_model") && Contains("2603 1/s") && Contains("yaw rate") &&
                      Contains("damping_yaw") && Contains("RK4's stability region") &&
                      Contains("vessel_substep_s <= 0.000998"));
    // The same damping with a sub-step inside the limit is accepted.
    CHECK_NOTHROW(
        ssmc::parse_scenario("[vessel_model]\ndamping_yaw = 100001\n[time]\nvessel_substep_s = "
                             "0.0009\n"));
    // The restoring of a nearly massless heave (ω = sqrt(K / M) = 7541 / 1e-3 ...).
    CHECK_THAT(error_of("[vessel_model]\nmass = 1e-3\nadded_mass_heave = 0\n"),
               Contains("vessel_model") && Contains("RK4's stability region"));
  }
  SECTION("added masses whose moments make the integration or the hull unstable") {
    CHECK_THAT(error_of("[vessel_model]\nadded_mass_surge = 213933\n"),
               Contains("vessel_model") && Contains("RK4's stability region"));
  }
  SECTION("waves that capsize the hull") {
    CHECK_THAT(error_of("[sea]\nsignificant_wave_height = 1\n"),
               Contains("sea.significant_wave_height = 1") && Contains("roll of 44.0 degrees") &&
                   Contains("capsize"));
    CHECK_NOTHROW(ssmc::parse_scenario("[sea]\nsignificant_wave_height = 0.6\n"));
    CHECK_NOTHROW(
        ssmc::parse_scenario("[sea]\nsignificant_wave_height = 1\nwaves_enabled = false\n"));
  }
  SECTION("a path-loss exponent that makes d^W overflow (raw Boost error)") {
    CHECK_THAT(error_of("[channel_u2v]\npath_loss_exponent = 1e6\n"),
               Contains("channel_u2v.path_loss_exponent = 1000000") && Contains("(0, 10]"));
    CHECK_THAT(error_of("[channel_s2v]\npath_loss_exponent = 11\n"),
               Contains("channel_s2v.path_loss_exponent = 11") && Contains("(0, 10]"));
  }
  SECTION("no Alice or no Eve") {
    CHECK_THAT(error_of("eve = []\n"),
               Contains("eve = [] (line 1)") && Contains("at least one [[eve]] is required"));
    CHECK_THAT(error_of("alice = []\n"),
               Contains("alice = [] (line 1)") && Contains("at least one [[alice]] is required"));
    ssmc::Scenario s = ssmc::default_scenario();
    s.eves.clear();
    CHECK_THROWS_WITH(ssmc::validate(s), Contains("at least one [[eve]]"));
    s = ssmc::default_scenario();
    s.alices.clear();
    CHECK_THROWS_WITH(ssmc::validate(s), Contains("at least one [[alice]]"));
  }
  SECTION("an episode of two orbits: start, middle and end see the satellite, the rest not") {
    // orbit.cpp searches passes from three elevations; with the Earth still and an episode of two
    // periods all three coincide, and every reset failed after 64 draws.
    const double half_period = 0.5 * ssmc::orbital_period_s(6371e3 + 900e3, 3.986004418e14);
    CHECK_THAT(error_of(fmt::format("[time]\nslot_count = 4\nslot_s = {}\n[earth]\nrotation = "
                                    "false\n",
                                    half_period)),
               Contains("satellite[0]") && Contains("only 0 of 128") &&
                   Contains("keep it there throughout"));
  }
  SECTION("an Earth turning faster than its break-up rate") {
    CHECK_THAT(error_of("[earth]\nradius_m = 1e8\nrotation_rate_radps = 1e-3\n"),
               Contains("earth.rotation_rate_radps = 0.001") &&
                   Contains("sqrt(gravitational_parameter / radius^3) = 1.996e-05"));
  }
  SECTION("a region narrower than 1 m") {
    CHECK_THAT(error_of("[region]\nx_min_m = 0\nx_max_m = 5e-324\n"),
               Contains("region.x_min_m = 0") && Contains("at least 1 m"));
  }
}

TEST_CASE("scenario: a name with quotes, backslashes and control characters reads back as written",
          "[scenario]") {
  ssmc::Scenario s = ssmc::default_scenario();
  s.name = "Eve's \"quiet\" sea \\ run\n2\t\x01";
  const std::string text = ssmc::to_toml(s);
  CHECK(ssmc::parse_scenario(text).name == s.name);
  CHECK(ssmc::scenario_hash(ssmc::parse_scenario(text)) == ssmc::scenario_hash(s));
}
