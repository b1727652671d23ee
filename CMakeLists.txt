cmake_minimum_required(VERSION 3.25)
project(ssmc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SSMC_BUILD_TESTS "Build the Catch2 tests" ON)
option(SSMC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SSMC_WITH_TORCH "Build the deep-RL solvers on LibTorch" ON)
option(SSMC_WITH_MPI "Build MPI support for distributed sweeps" ON)
# LibTorch's headers take about 20 s to parse per translation unit, more than half of a deep-RL
# file's compile time; the deep-RL library and its tests precompile them once per target.
option(SSMC_PRECOMPILE_TORCH "Precompile LibTorch's headers for the deep-RL targets" ON)
# Unity batches of the deep-RL sources: each batch parses LibTorch's headers and instantiates its
# templates once for several files (README, "Build options"). A change to one file rebuilds its batch.
option(SSMC_UNITY_TORCH "Compile the deep-RL library and tests in unity batches" ON)
set(SSMC_UNITY_TORCH_BATCH 8 CACHE STRING "Source files per unity batch of the deep-RL targets")

# Warnings are a private build setting, never a usage requirement.
add_library(ssmc_warnings INTERFACE)
target_compile_options(ssmc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations)
# Exported only because the static libraries name it (link-only: its options never reach a user).
set_target_properties(ssmc_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS ssmc_warnings EXPORT ssmcTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/SsmcLibrary.cmake)
add_subdirectory(lib)
add_subdirectory(pareto)
add_subdirectory(solvers)
add_subdirectory(experiments)

# The Python module (python/, docs/python.md), on by default where pybind11 is found. Debian's
# interpreter unless told otherwise: it is the one with python3-numpy and python3-pandas.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
set(ssmc_python_default OFF)
if(pybind11_FOUND AND Python3_FOUND)
  set(ssmc_python_default ON)
endif()
option(SSMC_BUILD_PYTHON "Build the ssmc Python module (pybind11)" ${ssmc_python_default})
if(SSMC_BUILD_PYTHON)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

include(cmake/SsmcPackage.cmake)

if(SSMC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(SSMC_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
