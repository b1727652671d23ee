# ssmc::drl — deep-RL agents on Debian's LibTorch (SAC, TransSAC, DDPG, TD3, PPO), and their trainer.
# GLOBAL: the tests and benchmarks in other directories link the imported torch targets too.
find_package(Torch REQUIRED GLOBAL)
# cblas_sgemm for the fused SAC heads (fused_mlp.cpp): the same libblas.so.3 LibTorch calls, which
# scripts/install-deps.sh points at OpenBLAS.
find_package(BLAS REQUIRED)

file(GLOB ssmc_drl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
ssmc_add_library(drl SOURCES ${ssmc_drl_sources}
  PUBLIC ssmc::core ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt ${CMAKE_DL_LIBS} ${BLAS_LIBRARIES})
target_compile_options(ssmc_drl PRIVATE -Wno-unused-parameter)
if(SSMC_PRECOMPILE_TORCH)
  target_precompile_headers(ssmc_drl PRIVATE <torch/torch.h>)
endif()
# The other targets that include LibTorch (ssmc-drl, the drl cell kind, tests, benchmark) use this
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
