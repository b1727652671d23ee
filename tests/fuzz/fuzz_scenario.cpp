// libFuzzer target: the scenario reader (TOML text -> Scenario, lib/src/scenario.cpp).
// Contract: parse_scenario either returns a scenario that validate() accepts or throws
// ssmc::ScenarioError (a std::invalid_argument) with one line naming key, value and rule. Anything
// else — another exception type, a sanitizer report, a crash, a hang — is a bug. An accepted
// scenario must also read back from its own TOML (to_toml) with the same canonical hash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "ssmc/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ssmc::Scenario scenario;
  try {
    scenario = ssmc::parse_scenario(text, "fuzz.toml");
  } catch (const std::invalid_argument&) {
    return 0;  // refused with the documented error
  }
  const std::string written = ssmc::to_toml(scenario);
  const ssmc::Scenario again = ssmc::parse_scenario(written, "fuzz.toml (written back)");
  if (ssmc::scenario_hash(again) != ssmc::scenario_hash(scenario)) {
    std::fprintf(stderr, "scenario does not read back the same from:\n%s\n", written.c_str());
    std::abort();
  }
  return 0;
}
