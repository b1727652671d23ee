// libFuzzer target: the study reader (TOML text -> Study, experiments/src/study.cpp), in both its
// full, quick and paper variants. Contract: parse_study returns a Study or throws
// std::invalid_argument (ssmc::ScenarioError for the scenario parts) naming the file, the key and
// the rule; anything else is a bug. A relative scenario_file is read from tests/fuzz/data
// (SSMC_FUZZ_DATA_DIR).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "ssmc/experiments/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using ssmc::experiments::StudyVariant;
  for (const StudyVariant variant :
       {StudyVariant::full, StudyVariant::quick, StudyVariant::paper}) {
    try {
      ssmc::experiments::parse_study(text, "fuzz-study.toml", variant, SSMC_FUZZ_DATA_DIR);
    } catch (const std::invalid_argument&) {
      // refused with the documented error
    }
  }
  return 0;
}
