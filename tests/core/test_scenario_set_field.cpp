// Setting one scenario field by its dotted key (a study's grid point): typed through the field
// table, the same value as the TOML reader gives, and a key that names no field refused whole.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "ssmc/scenario.hpp"

using ssmc::Scenario;
using ssmc::ScenarioError;

namespace {

std::string error_of(const std::string& key, const nlohmann::json& value) {
  Scenario s = ssmc::default_scenario();
  try {
    ssmc::set_scenario_field(s, key, value, "grid.toml");
  } catch (const ScenarioError& e) {
    CHECK(ssmc::scenario_hash(s) == ssmc::scenario_hash(ssmc::default_scenario()));
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("set_scenario_field gives the scenario the TOML reader gives", "[scenario]") {
  Scenario set = ssmc::default_scenario();
  ssmc::set_scenario_field(set, "uav_model.power_max_dbm", 15.5, "grid.toml");
  ssmc::set_scenario_field(set, "time.slot_count", 30, "grid.toml");
  ssmc::set_scenario_field(set, "time.slot_s", 2, "grid.toml");  // an integer for a real
  ssmc::set_scenario_field(set, "jamming.alice_cancels", true, "grid.toml");
  ssmc::set_scenario_field(set, "name", "gridded", "grid.toml");
  const Scenario read = ssmc::parse_scenario(
      "name = \"gridded\"\n[uav_model]\npower_max_dbm = 15.5\n[time]\nslot_count = 30\n"
      "slot_s = 2\n[jamming]\nalice_cancels = true\n",
      "same.toml");
  CHECK(set.uav.power_max_dbm == 15.5);
  CHECK(set.time.slot_count == 30);
  CHECK(set.time.slot_s == 2.0);
  CHECK(set.jamming.alice_cancels);
  CHECK(set.name == "gridded");
  CHECK(ssmc::scenario_hash(set) == ssmc::scenario_hash(read));
}

TEST_CASE("set_scenario_field refuses a key that names no field, naming it", "[scenario]") {
  // Spliced into TOML text this key set time.slot_count = 3 and commented the value out.
  const std::string hostile = error_of("time.slot_count = 3\n#", 40);
  CHECK_THAT(hostile, Catch::Contains("grid.toml: \"time.slot_count = 3\\n#\": unknown key"));
  CHECK_THAT(hostile, Catch::Contains("known keys of [time] are slot_count"));
  CHECK(hostile.find('\n') == std::string::npos);
  CHECK_THAT(error_of("radio.no_such_key", 1.0),
             Catch::Contains("radio.no_such_key: unknown key; known keys of [radio]"));
  CHECK_THAT(error_of("radios.noise_dbm", 1.0),
             Catch::Contains("radios.noise_dbm: unknown section; the sections"));
  // The arrays of tables are set in the scenario file, not by a key.
  CHECK_THAT(error_of("alice.start_x_m", 1.0), Catch::Contains("alice.start_x_m: unknown section"));
  CHECK_THAT(error_of("slot_count", 3), Catch::Contains("slot_count: not a field of the scenario"));
  CHECK_THAT(error_of("time.slot_count.x", 3),
             Catch::Contains("unknown key; known keys of [time]"));
  CHECK_THAT(error_of("name", 3), Catch::Contains("name: expected a string"));
}

TEST_CASE("set_scenario_field: values are checked as the reader checks them", "[scenario]") {
  CHECK_THAT(error_of("radio.noise_dbm", std::numeric_limits<double>::quiet_NaN()),
             Catch::Contains("radio.noise_dbm = nan: must be a finite number"));
  CHECK_THAT(error_of("radio.noise_dbm", std::numeric_limits<double>::infinity()),
             Catch::Contains("radio.noise_dbm = inf: must be a finite number"));
  CHECK_THAT(error_of("time.slot_count", std::numeric_limits<double>::infinity()),
             Catch::Contains("got a non-finite number"));
  CHECK_THAT(error_of("time.slot_count", 2.5), Catch::Contains("expected an integer"));
  CHECK_THAT(error_of("jamming.alice_cancels", 1), Catch::Contains("expected true or false"));
  CHECK_THAT(error_of("uav_model.power_max_dbm", 1000.0), Catch::Contains("power_max_dbm"));
  // Cross-field rules too: P_min must stay below P_max.
  CHECK_THAT(error_of("uav_model.power_max_dbm", -50.0),
             Catch::Contains("grid.toml: uav_model.power_min_dbm = -40 > uav_model.power_max_dbm"));
}
