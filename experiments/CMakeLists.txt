# ssmc::experiments — the `ssmc` program (experiments/app) and, later, sweeps and the result store.
add_library(ssmc_core_cli STATIC app/core_cli.cpp)
target_include_directories(ssmc_core_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(ssmc_core_cli PUBLIC ssmc::core CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)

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
  src/cell_filter.cpp
  src/drl_cell_options.cpp
  src/cell_result.cpp
  src/episode_metrics.cpp
  src/cell_kinds.cpp
  src/cell_execution.cpp
  src/result_store.cpp
  src/sweep_ledger.cpp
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
endif()
if(SSMC_WITH_MPI)
  # Debian's sequential MUMPS (under Ipopt) exports stub MPI_Init & co., which must not shadow
  # Open MPI's. The C API through the C++ target (the project enables only CXX), no C++ bindings.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Usage requirements of the experiments code, shared by its object library and both variants.
function(ssmc_experiments_setup name)
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name}
    PUBLIC ssmc::core ssmc::pareto nlohmann_json::nlohmann_json SQLite::SQLite3
    PRIVATE tomlplusplus::tomlplusplus fmt::fmt Threads::Threads ssmc_warnings)
  if(SSMC_WITH_MPI)
    target_link_libraries(${name} PRIVATE MPI::MPI_CXX)
    target_compile_definitions(${name} PRIVATE SSMC_EXPERIMENTS_WITH_MPI=1)
  endif()
  if(ssmc_experiments_offline)
    target_link_libraries(${name} PRIVATE ssmc::solvers)
    target_compile_definitions(${name} PRIVATE SSMC_EXPERIMENTS_WITH_SOLVERS=1)
  endif()
endfunction()

# Only cell_kinds.cpp and evaluate.cpp depend on whether the deep-RL part is in: the other sources
# are compiled once for both variants.
set(ssmc_experiments_variant_sources src/cell_kinds.cpp src/evaluate.cpp)
# cell_kinds.cpp includes no LibTorch: it skips the deep-RL variant's precompiled header.
set_source_files_properties(src/cell_kinds.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
set(ssmc_experiments_common_sources ${ssmc_experiments_sources})
list(REMOVE_ITEM ssmc_experiments_common_sources ${ssmc_experiments_variant_sources})
add_library(ssmc_experiments_common OBJECT ${ssmc_experiments_common_sources})
set_target_properties(ssmc_experiments_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
ssmc_experiments_setup(ssmc_experiments_common)

# The experiments library, with the deep-RL cell kind (`with_drl`) or without it. Without it in a
# build that has LibTorch, the kind names the program that has it (`drl_program`), so that `ssmc`,
# which links no LibTorch, hands such work to `ssmc-drl` (docs/experiments.md, "Two programs").
function(ssmc_experiments_library name with_drl drl_program)
  set(sources ${ssmc_experiments_variant_sources} $<TARGET_OBJECTS:ssmc_experiments_common>)
  if(with_drl)
    list(APPEND sources src/drl_cell.cpp)
  endif()
  add_library(${name} ${sources})
  ssmc_experiments_setup(${name})
  if(with_drl)
    target_link_libraries(${name} PRIVATE ssmc::drl)
    target_compile_definitions(${name} PRIVATE SSMC_EXPERIMENTS_WITH_DRL=1)
    ssmc_reuse_torch_pch(${name})
  elseif(drl_program)
    target_compile_definitions(${name} PRIVATE SSMC_EXPERIMENTS_DRL_PROGRAM="${drl_program}")
  endif()
endfunction()

ssmc_experiments_library(ssmc_experiments ${ssmc_experiments_drl} "")
add_library(ssmc::experiments ALIAS ssmc_experiments)
set_target_properties(ssmc_experiments PROPERTIES EXPORT_NAME experiments)  # the CMake package
install(TARGETS ssmc_experiments EXPORT ssmcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_library(ssmc_experiments_cli_objects OBJECT src/cli.cpp)
target_include_directories(ssmc_experiments_cli_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssmc_experiments_cli_objects
  PUBLIC ssmc_experiments_common CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)
function(ssmc_experiments_cli_library name experiments)
  add_library(${name} $<TARGET_OBJECTS:ssmc_experiments_cli_objects>)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${experiments} CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)
endfunction()
ssmc_experiments_cli_library(ssmc_experiments_cli ssmc_experiments)
add_library(ssmc::experiments_cli ALIAS ssmc_experiments_cli)

# A program: the core CLI and each area's CLI library that the build has (`areas`), the
# experiments CLI `experiments_cli`.
function(ssmc_program name experiments_cli areas)
  add_executable(${name} app/main.cpp app/cli_checks.cpp)
  target_link_libraries(${name} PRIVATE ssmc_core_cli CLI11::CLI11 fmt::fmt ssmc_warnings)
  if(SSMC_WITH_MPI)
    # The program names libmpi directly, so it precedes libdmumps_seq in the dynamic symbol lookup.
    target_link_libraries(${name} PRIVATE MPI::MPI_CXX)
  endif()
  foreach(area ${areas})
    if(TARGET ssmc_${area}_cli)
      target_link_libraries(${name} PRIVATE ssmc_${area}_cli)
      string(TOUPPER ${area} AREA)
      target_compile_definitions(${name} PRIVATE SSMC_HAVE_${AREA}_CLI=1)
    endif()
  endforeach()
  target_link_libraries(${name} PRIVATE ${experiments_cli})
  target_compile_definitions(${name} PRIVATE SSMC_HAVE_EXPERIMENTS_CLI=1)
endfunction()

if(ssmc_experiments_drl)
  # Two programs (docs/experiments.md, "Two programs"): `ssmc-drl` has everything; `ssmc` links no
  # LibTorch and starts in milliseconds, and hands `train`, `bench`, `evaluate --checkpoint` and
  # sweeps with learner cells to `ssmc-drl` beside it (execv, same arguments).
  ssmc_program(ssmc-drl ssmc_experiments_cli "pareto;solvers;drl")
  ssmc_experiments_library(ssmc_experiments_lite OFF ssmc-drl)
  ssmc_experiments_cli_library(ssmc_experiments_cli_lite ssmc_experiments_lite)
  ssmc_program(ssmc ssmc_experiments_cli_lite "pareto;solvers")
  target_compile_definitions(ssmc PRIVATE SSMC_DRL_PROGRAM="ssmc-drl")
  add_dependencies(ssmc ssmc-drl)
  install(TARGETS ssmc-drl RUNTIME DESTINATION bin)
else()
  ssmc_program(ssmc ssmc_experiments_cli "pareto;solvers")
endif()
install(TARGETS ssmc RUNTIME DESTINATION bin)
