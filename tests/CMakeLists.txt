# One Catch2 executable per area, each registered with CTest test by test (catch_discover_tests).
# Labels: "slow" marks learning checks and long runs; CI runs them too.

# Catch's implementation and main, compiled once for every area.
add_library(ssmc_catch_main STATIC catch_main.cpp)
target_link_libraries(ssmc_catch_main PUBLIC Catch2::Catch2 PRIVATE ssmc_warnings)

# SHARD_BY_FILE: the tests that are not [slow] run as one CTest test per source file (Catch's
# "#file" tags) instead of one process per test case, for binaries whose start-up (LibTorch: about
# 2 s) is longer than most of their test cases; the [slow] ones stay one test each.
function(ssmc_add_test_executable name)
  cmake_parse_arguments(ARG "SHARD_BY_FILE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} ssmc_catch_main ssmc_warnings)
  target_compile_definitions(${name} PRIVATE
    SSMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SSMC_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  # Catch tests tagged [slow] are labelled NAME_slow, which `ctest -L slow` and `-L NAME` both match
  # (labels are regular expressions there; one label, as Catch.cmake cannot pass a list).
  set(has_slow FALSE)
  foreach(source ${ARG_SOURCES})
    get_filename_component(path ${source} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    file(READ ${path} text)
    string(FIND "${text}" "[slow]" at)
    if(NOT at EQUAL -1)
      set(has_slow TRUE)
    endif()
  endforeach()
  if(ARG_SHARD_BY_FILE)
    foreach(source ${ARG_SOURCES})
      get_filename_component(path ${source} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
      file(READ ${path} text)
      string(FIND "${text}" "TEST_CASE(" at)
      if(at EQUAL -1)
        continue()
      endif()
      get_filename_component(stem ${source} NAME_WE)
      # -w NoTests: a shard that matches no test case fails instead of passing empty.
      add_test(NAME ${name}.${stem}
               COMMAND ${name} "-#" "[#${stem}]~[slow]" -w NoTests)
      set_tests_properties(${name}.${stem} PROPERTIES LABELS "${name}")
    endforeach()
    if(has_slow)
      catch_discover_tests(${name} TEST_SPEC "[slow]" PROPERTIES LABELS "${name}_slow" COST 1000)
    endif()
  elseif(has_slow)
    catch_discover_tests(${name} TEST_SPEC "~[slow]" PROPERTIES LABELS "${name}")
    # COST: with no timings of an earlier run (a fresh CI machine) CTest starts the costliest tests
    # first, so a minutes-long learning check does not start last and run alone on one core.
    catch_discover_tests(${name} TEST_SPEC "[slow]" PROPERTIES LABELS "${name}_slow" COST 1000)
  else()
    catch_discover_tests(${name} PROPERTIES LABELS "${name}")
  endif()
endfunction()

add_subdirectory(support)
foreach(area core pareto solvers drl experiments notebooks scripts python package)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The ssmc program end to end (files written, bad input refused with exit code 2).
if(TARGET ssmc)
  add_test(NAME cli.ssmc_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:ssmc>)
  set_tests_properties(cli.ssmc_end_to_end PROPERTIES LABELS "cli" COST 500)
  add_test(NAME cli.input_checks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/input_checks_test.sh $<TARGET_FILE:ssmc>)
  set_tests_properties(cli.input_checks PROPERTIES LABELS "cli")
endif()
if(TARGET ssmc AND TARGET ssmc-drl)
  add_test(NAME cli.two_programs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/two_programs_test.sh $<TARGET_FILE:ssmc>)
  set_tests_properties(cli.two_programs PROPERTIES LABELS "cli")
endif()

# libFuzzer targets of the readers (clang++ only; the `fuzz` preset, docs/reliability.md).
option(SSMC_BUILD_FUZZERS "Build the libFuzzer targets of the readers" OFF)
if(SSMC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
