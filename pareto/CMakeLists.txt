# ssmc::pareto — the front format, dominance, hypervolume, indicators and statistics across seeds.
# The library is pagmo-free and CLI-free; pagmo is only the oracle in tests and the peer in benchmarks.
file(GLOB ssmc_pareto_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER ssmc_pareto_sources EXCLUDE REGEX ".*/src/cli\\.cpp$")
add_library(ssmc_pareto ${ssmc_pareto_sources})
add_library(ssmc::pareto ALIAS ssmc_pareto)
target_include_directories(ssmc_pareto PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ssmc_pareto PUBLIC ssmc::core PRIVATE nlohmann_json::nlohmann_json fmt::fmt ssmc_warnings)
set_target_properties(ssmc_pareto PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(ssmc_pareto PROPERTIES EXPORT_NAME pareto)  # the CMake package
install(TARGETS ssmc_pareto EXPORT ssmcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli.cpp)
  add_library(ssmc_pareto_cli ${CMAKE_CURRENT_SOURCE_DIR}/src/cli.cpp)
  add_library(ssmc::pareto_cli ALIAS ssmc_pareto_cli)
  target_link_libraries(ssmc_pareto_cli PUBLIC ssmc::pareto CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)
  set_target_properties(ssmc_pareto_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
