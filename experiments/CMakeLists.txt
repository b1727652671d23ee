# ssmc::experiments — study files, cell kinds, the SQLite result store, sweeps (threads, MPI),
# reports — and the programs (app/): `ssmc`, and `ssmc-drl` in a build with LibTorch.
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

set(ssmc_experiments_public ssmc::core ssmc::pareto nlohmann_json::nlohmann_json SQLite::SQLite3)
set(ssmc_experiments_private tomlplusplus::tomlplusplus fmt::fmt Threads::Threads)
# The private settings of the experiments code, shared by its object library and both variants.
function(ssmc_experiments_setup name)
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
target_include_directories(ssmc_experiments_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ssmc_experiments_common PUBLIC ${ssmc_experiments_public}
                                              PRIVATE ${ssmc_experiments_private} ssmc_warnings)
ssmc_experiments_setup(ssmc_experiments_common)

# The experiments library ssmc::NAME, with the deep-RL cell kind (`with_drl`) or without it.
# Without it in a build that has LibTorch, the kind names the program that has it (`drl_program`)
# in the reason it is not built; only the library with everything is installed.
function(ssmc_experiments_library name with_drl drl_program)
  set(sources ${ssmc_experiments_variant_sources} $<TARGET_OBJECTS:ssmc_experiments_common>)
  if(with_drl)
    list(APPEND sources src/drl_cell.cpp)
  endif()
  set(installed "")
  if(drl_program)
    set(installed NOT_INSTALLED)
  endif()
  ssmc_add_library(${name} SOURCES ${sources} ${installed}
    PUBLIC ${ssmc_experiments_public} PRIVATE ${ssmc_experiments_private})
  ssmc_experiments_setup(ssmc_${name})
  if(with_drl)
    target_link_libraries(ssmc_${name} PRIVATE ssmc::drl)
    target_compile_definitions(ssmc_${name} PRIVATE SSMC_EXPERIMENTS_WITH_DRL=1)
    ssmc_reuse_torch_pch(ssmc_${name})
  elseif(drl_program)
    target_compile_definitions(ssmc_${name} PRIVATE SSMC_EXPERIMENTS_DRL_PROGRAM="${drl_program}")
  endif()
endfunction()
ssmc_experiments_library(experiments ${ssmc_experiments_drl} "")

# The programs (app/): every subcommand is registered there, on the functions the libraries
# expose. Their sources but main.cpp and the deep-RL commands are compiled once for both programs.
add_library(ssmc_app_objects OBJECT
  app/cli_checks.cpp
  app/core_commands.cpp
  app/pareto_commands.cpp
  app/solvers_commands.cpp
  app/experiments_commands.cpp
  app/launcher.cpp)
target_link_libraries(ssmc_app_objects
  PUBLIC ssmc_experiments_common ssmc::solvers CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)
# main.cpp includes no LibTorch: it skips the deep-RL program's precompiled header.
set_source_files_properties(app/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

# A program on the experiments library `experiments`. `drl_program`: the program of this build
# that has the deep-RL part, where this one lacks it (app/launcher.hpp).
function(ssmc_program name experiments drl_program)
  add_executable(${name} app/main.cpp)
  if(SSMC_WITH_MPI)
    # The program names libmpi directly and first, so it precedes libdmumps_seq (under Ipopt, with
    # its stub MPI_Init) in the dynamic symbol lookup.
    target_link_libraries(${name} PRIVATE MPI::MPI_CXX)
  endif()
  target_link_libraries(${name}
    PRIVATE ssmc_app_objects ${experiments} ssmc::solvers CLI11::CLI11 fmt::fmt ssmc_warnings)
  if(drl_program)
    target_compile_definitions(${name} PRIVATE SSMC_DRL_PROGRAM="${drl_program}")
  endif()
endfunction()

if(ssmc_experiments_drl)
  # Two programs (docs/experiments.md, "Two programs"): `ssmc-drl` has everything; `ssmc` links no
  # LibTorch and starts in milliseconds, and hands `train`, `bench`, `evaluate --checkpoint`,
  # `options` of the drl kind and sweeps of studies with learners to `ssmc-drl` beside it (execv,
  # same arguments), decided from the command line before anything starts (app/launcher.hpp).
  ssmc_program(ssmc-drl ssmc::experiments "")
  target_sources(ssmc-drl PRIVATE app/drl_commands.cpp)
  target_link_libraries(ssmc-drl PRIVATE ssmc::drl)
  target_compile_definitions(ssmc-drl PRIVATE SSMC_APP_WITH_DRL=1)
  ssmc_reuse_torch_pch(ssmc-drl)
  ssmc_experiments_library(experiments_lite OFF ssmc-drl)
  ssmc_program(ssmc ssmc::experiments_lite ssmc-drl)
  add_dependencies(ssmc ssmc-drl)
  install(TARGETS ssmc-drl RUNTIME DESTINATION bin)
else()
  ssmc_program(ssmc ssmc::experiments "")
endif()
install(TARGETS ssmc RUNTIME DESTINATION bin)
