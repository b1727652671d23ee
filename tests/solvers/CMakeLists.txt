file(GLOB ssmc_solvers_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ssmc_add_test_executable(ssmc_solvers_tests SOURCES ${ssmc_solvers_test_sources}
  LIBS ssmc::solvers ssmc::pareto ssmc::core ssmc_test_problems)
