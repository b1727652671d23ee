# ssmc::experiments — the `ssmc` program (experiments/app) and, later, sweeps and the result store.
add_library(ssmc_core_cli STATIC app/core_cli.cpp)
target_include_directories(ssmc_core_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(ssmc_core_cli PUBLIC ssmc::core CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)

add_executable(ssmc app/main.cpp app/cli_checks.cpp)
target_link_libraries(ssmc PRIVATE ssmc_core_cli CLI11::CLI11 fmt::fmt ssmc_warnings)

# ssmc::experiments — study files, cell kinds, the SQLite result store, sweeps (threads, MPI), reports.
find_package(SQLite3 REQUIRED)
option(SSMC_EXPERIMENTS_WITH_SOLVERS "Offline solvers as a cell kind of sweeps" ON)
set(ssmc_experiments_offline OFF)
if(SSMC_EXPERIMENTS_WITH_SOLVERS AND TARGET ssmc::solvers)
  set(ssmc_experiments_offline ON)
endif()
set(ssmc_experiments_sources
  src/sqlite.cpp
  src/study.cpp
  src/cell.cpp
  src/cell_result.cpp
  src/episode_metrics.cpp
  src/cell_kinds.cpp
  src/cell_execution.cpp
  src/result_store.cpp
  src/sweep.cpp
  src/sweep_mpi.cpp
  src/report.cpp
  src/evaluate.cpp)
if(ssmc_experiments_offline)
  list(APPEND ssmc_experiments_sources src/offline_cell.cpp)
endif()
set(ssmc_experiments_drl OFF)
if(TARGET ssmc::drl)
  set(ssmc_experiments_drl ON)
  list(APPEND ssmc_experiments_sources src/drl_cell.cpp)
endif()
add_library(ssmc_experiments ${ssmc_experiments_sources})
add_library(ssmc::experiments ALIAS ssmc_experiments)
target_include_directories(ssmc_experiments
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ssmc_experiments
  PUBLIC ssmc::core ssmc::pareto nlohmann_json::nlohmann_json SQLite::SQLite3
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt Threads::Threads ssmc_warnings)
if(SSMC_WITH_MPI)
  # Debian's sequential MUMPS (under Ipopt) exports stub MPI_Init & co., which must not shadow
  # Open MPI's. The C API through the C++ target (the project enables only CXX), no C++ bindings.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(ssmc_experiments PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ssmc_experiments PRIVATE SSMC_EXPERIMENTS_WITH_MPI=1)
  # The program names libmpi directly, so it precedes libdmumps_seq in the dynamic symbol lookup.
  target_link_libraries(ssmc PRIVATE MPI::MPI_CXX)
endif()
if(ssmc_experiments_offline)
  target_link_libraries(ssmc_experiments PRIVATE ssmc::solvers)
  target_compile_definitions(ssmc_experiments PRIVATE SSMC_EXPERIMENTS_WITH_SOLVERS=1)
endif()
if(ssmc_experiments_drl)
  target_link_libraries(ssmc_experiments PRIVATE ssmc::drl)
  target_compile_definitions(ssmc_experiments PRIVATE SSMC_EXPERIMENTS_WITH_DRL=1)
endif()
set_target_properties(ssmc_experiments PROPERTIES EXPORT_NAME experiments)  # the CMake package
install(TARGETS ssmc_experiments EXPORT ssmcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_library(ssmc_experiments_cli src/cli.cpp)
add_library(ssmc::experiments_cli ALIAS ssmc_experiments_cli)
target_include_directories(ssmc_experiments_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssmc_experiments_cli
  PUBLIC ssmc::experiments CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)
# Each area's CLI library is linked and registered when that area builds it.
foreach(area pareto solvers drl experiments)
  if(TARGET ssmc_${area}_cli)
    target_link_libraries(ssmc PRIVATE ssmc_${area}_cli)
    string(TOUPPER ${area} AREA)
    target_compile_definitions(ssmc PRIVATE SSMC_HAVE_${AREA}_CLI=1)
  endif()
endforeach()
install(TARGETS ssmc RUNTIME DESTINATION bin)
