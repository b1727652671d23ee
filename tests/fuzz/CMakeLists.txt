# libFuzzer targets of the readers (docs/reliability.md): built only with SSMC_BUILD_FUZZERS=ON and
# clang++ (the `fuzz` preset). Every ssmc source of the build is compiled with
# -fsanitize=fuzzer-no-link,address,undefined (the preset's CMAKE_CXX_FLAGS); the targets add the
# libFuzzer driver. The study and checkpoint-manifest targets compile their reader's source file
# directly: the first so the fuzz build needs no SQLite/MPI/result-store code, the second because
# ssmc::drl needs LibTorch and the manifest part does not.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SSMC_BUILD_FUZZERS needs clang++ (libFuzzer); use the `fuzz` preset")
endif()

function(ssmc_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} ssmc_warnings)
  target_include_directories(${name} PRIVATE ${ARG_INCLUDES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND ssmc_fuzzers ${name})
  set(ssmc_fuzzers ${ssmc_fuzzers} PARENT_SCOPE)
endfunction()

set(ssmc_fuzzers)
ssmc_add_fuzzer(fuzz_scenario LIBS ssmc::core)
ssmc_add_fuzzer(fuzz_study
  SOURCES ${PROJECT_SOURCE_DIR}/experiments/src/study.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/experiments/include
  LIBS ssmc::core tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(fuzz_study PRIVATE
  SSMC_FUZZ_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
ssmc_add_fuzzer(fuzz_front_csv LIBS ssmc::pareto)
ssmc_add_fuzzer(fuzz_checkpoint_manifest
  SOURCES ${PROJECT_SOURCE_DIR}/solvers/drl/src/checkpoint_manifest.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/solvers/drl/include
  LIBS fmt::fmt nlohmann_json::nlohmann_json)
add_custom_target(ssmc_fuzzers DEPENDS ${ssmc_fuzzers})

# A smoke run of every target over its seed corpus and 2000 mutated inputs (label "fuzz"; not in
# CI, which does not build the fuzzers). scripts/fuzz.sh runs the long campaign.
# The first corpus folder receives the new inputs libFuzzer finds, so it is one in the build tree.
foreach(fuzzer ${ssmc_fuzzers})
  set(corpus ${fuzzer})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus/${corpus})
  add_test(NAME ${fuzzer}_smoke
    COMMAND ${fuzzer} -runs=2000 -max_len=8192 -timeout=10 -seed=1
      ${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus/${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  set_tests_properties(${fuzzer}_smoke PROPERTIES LABELS "fuzz" TIMEOUT 600)
endforeach()
