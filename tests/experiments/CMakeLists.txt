ssmc_add_test_executable(ssmc_experiments_tests
  SOURCES helpers.cpp test_study.cpp test_result_store.cpp test_sweep.cpp test_cell_filter.cpp test_report.cpp
  LIBS ssmc::experiments fmt::fmt)
if(TARGET ssmc::solvers)
  target_sources(ssmc_experiments_tests PRIVATE test_front_rows.cpp)
  target_link_libraries(ssmc_experiments_tests PRIVATE ssmc::solvers)
endif()
if(TARGET ssmc::drl)
  target_sources(ssmc_experiments_tests PRIVATE test_drl_cell.cpp test_mpi_learner.cpp)
  find_package(SQLite3 REQUIRED)
  # ssmc::drl for the agent's declaration (test_drl_cell.cpp compares the cell's shortcuts to it).
  target_link_libraries(ssmc_experiments_tests PRIVATE SQLite::SQLite3 ssmc::drl)
endif()
# The resume and MPI tests start the ssmc program as a child process.
add_dependencies(ssmc_experiments_tests ssmc)
target_compile_definitions(ssmc_experiments_tests PRIVATE SSMC_PROGRAM="$<TARGET_FILE:ssmc>"
  SSMC_MPIRUN="${MPIEXEC_EXECUTABLE}")
