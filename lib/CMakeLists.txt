# ssmc::core — units, random streams, scenario, system models, environment, generic problem.
file(GLOB_RECURSE ssmc_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ssmc_core ${ssmc_core_sources})
add_library(ssmc::core ALIAS ssmc_core)
target_include_directories(ssmc_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ssmc_core
  PUBLIC Eigen3::Eigen Boost::headers
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt ssmc_warnings)
set_target_properties(ssmc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The CMake package (cmake/SsmcPackage.cmake): ssmc::core and its headers.
set_target_properties(ssmc_core PROPERTIES EXPORT_NAME core)
install(TARGETS ssmc_core EXPORT ssmcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
