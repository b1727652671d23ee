# ssmc::core — units, random streams, scenario, system models, environment, generic problem.
file(GLOB_RECURSE ssmc_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
ssmc_add_library(core SOURCES ${ssmc_core_sources}
  PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
