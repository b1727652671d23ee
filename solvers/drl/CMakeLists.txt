# ssmc::drl — deep-RL agents on Debian's LibTorch (SAC, TransSAC, DDPG, TD3, PPO), their trainer and CLI.
# GLOBAL: the tests and benchmarks in other directories link the imported torch targets too.
find_package(Torch REQUIRED GLOBAL)
# cblas_sgemm for the fused SAC heads (fused_mlp.cpp): the same libblas.so.3 LibTorch calls, which
# scripts/install-deps.sh points at OpenBLAS.
find_package(BLAS REQUIRED)

file(GLOB ssmc_drl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER ssmc_drl_sources EXCLUDE REGEX ".*/cli\\.cpp$")
add_library(ssmc_drl ${ssmc_drl_sources})
add_library(ssmc::drl ALIAS ssmc_drl)
target_include_directories(ssmc_drl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ssmc_drl
  PUBLIC ssmc::core ssmc::pareto ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt ${CMAKE_DL_LIBS} ${BLAS_LIBRARIES} ssmc_warnings)
target_compile_options(ssmc_drl PRIVATE -Wno-unused-parameter)
if(SSMC_PRECOMPILE_TORCH)
  target_precompile_headers(ssmc_drl PRIVATE <torch/torch.h>)
endif()
set_target_properties(ssmc_drl PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The other targets that include LibTorch (the CLI, the drl cell kind, tests, benchmark) use this
# library's precompiled header instead of parsing LibTorch again or precompiling it again. GCC takes
# a precompiled header only when the options that change code generation match, so they compile
# with the library's -fPIC (an executable's objects would otherwise get the default -fPIE) and its
# warning options; -Winvalid-pch says so in the build log if GCC refuses it anyway.
function(ssmc_reuse_torch_pch target)
  if(SSMC_PRECOMPILE_TORCH)
    target_compile_options(${target} PRIVATE -fPIC -Wno-unused-parameter -Winvalid-pch)
    # The library's command-line macros too (it links fmt, a shared library here).
    target_compile_definitions(${target} PRIVATE FMT_SHARED)
    target_precompile_headers(${target} REUSE_FROM ssmc_drl)
  endif()
endfunction()
if(SSMC_UNITY_TORCH)
  set_target_properties(ssmc_drl PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SSMC_UNITY_TORCH_BATCH})
endif()
set_target_properties(ssmc_drl PROPERTIES EXPORT_NAME drl)  # the CMake package
install(TARGETS ssmc_drl EXPORT ssmcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The `ssmc train|evaluate|bench` subcommands (CLI11), linked into experiments/app.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli.cpp)
  add_library(ssmc_drl_cli ${CMAKE_CURRENT_SOURCE_DIR}/src/cli.cpp)
  add_library(ssmc::drl_cli ALIAS ssmc_drl_cli)
  target_link_libraries(ssmc_drl_cli PUBLIC ssmc::drl CLI11::CLI11 PRIVATE fmt::fmt ssmc_warnings)
  ssmc_reuse_torch_pch(ssmc_drl_cli)
endif()
