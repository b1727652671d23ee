# ssmc::pareto — the front format, dominance, hypervolume, indicators and statistics across seeds.
# The library is pagmo-free and CLI-free; pagmo is only the oracle in tests and the peer in benchmarks.
file(GLOB ssmc_pareto_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
ssmc_add_library(pareto SOURCES ${ssmc_pareto_sources}
  PUBLIC ssmc::core
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
