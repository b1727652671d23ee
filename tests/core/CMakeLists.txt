file(GLOB ssmc_core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ssmc_add_test_executable(ssmc_core_tests SOURCES ${ssmc_core_test_sources} LIBS ssmc::core ssmc_test_problems)
