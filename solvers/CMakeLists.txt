# ssmc::solvers — offline solvers of the generic problem (NLopt, Ipopt, pagmo, MOPSO, MSSA).
if(SSMC_WITH_TORCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/drl/CMakeLists.txt)
  add_subdirectory(drl)
endif()

# Debian ships two NLopt CMake packages (nlopt and nlopt_cxx) under the one name NLopt; both give
# the C API that nlopt.hpp wraps. Take whichever target the found package defines.
find_package(NLopt 2.7 REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(ssmc_nlopt_target NLopt::nlopt_cxx)
else()
  set(ssmc_nlopt_target NLopt::nlopt)
endif()
find_package(Pagmo 2.18 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

set(ssmc_solvers_sources
  src/options.cpp
  src/result.cpp
  src/scalarised_problem.cpp
  src/nlopt_solver.cpp
  src/ipopt_solver.cpp
  src/sweep.cpp
  src/detail/blas_threads.cpp
  src/detail/feasible_archive.cpp
  src/detail/swarm_member.cpp
  src/pagmo_solvers.cpp
  src/mopso.cpp
  src/mssa.cpp
  src/registry.cpp
  src/clairvoyant_front.cpp
  src/ssmcmop_setup.cpp
  src/offline_mode.cpp)
ssmc_add_library(solvers SOURCES ${ssmc_solvers_sources}
  PUBLIC ssmc::core ssmc::pareto
  PRIVATE ${ssmc_nlopt_target} Pagmo::pagmo PkgConfig::IPOPT fmt::fmt)
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(ssmc_solvers PRIVATE OpenMP::OpenMP_CXX)
  target_compile_definitions(ssmc_solvers PRIVATE SSMC_SOLVERS_WITH_OPENMP=1)
endif()
