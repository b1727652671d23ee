find_package(Pagmo REQUIRED)
file(GLOB ssmc_pareto_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# test_cli.cpp parses `ssmc pareto` command lines with the program's own registration of them.
list(APPEND ssmc_pareto_test_sources ${PROJECT_SOURCE_DIR}/experiments/app/pareto_commands.cpp)
ssmc_add_test_executable(ssmc_pareto_tests SOURCES ${ssmc_pareto_test_sources}
  LIBS ssmc::pareto Pagmo::pagmo nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(ssmc_pareto_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiments/app)
