# Code the tests share that is no part of the libraries: the standard multi-objective test problems
# (ZDT1-3, DTLZ2) on ssmc::core's generic problem interface, for the core and solver tests.
add_library(ssmc_test_problems STATIC src/test_problems.cpp)
target_include_directories(ssmc_test_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssmc_test_problems PUBLIC ssmc::core PRIVATE ssmc_warnings)
