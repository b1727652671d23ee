# Tests of ssmc::drl: shared parts, agents and their learning checks on Pendulum-v1 (tagged [slow]).
if(TARGET ssmc::drl)
  file(GLOB ssmc_drl_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  ssmc_add_test_executable(ssmc_drl_tests SHARD_BY_FILE SOURCES ${ssmc_drl_test_sources}
                           LIBS ssmc::drl)
  # The library's precompiled header. LibTorch comes first in every file this way, before Catch,
  # so Catch's CHECK is the one defined (glog has one too).
  ssmc_reuse_torch_pch(ssmc_drl_tests)
  if(SSMC_UNITY_TORCH)
    set_target_properties(ssmc_drl_tests PROPERTIES
      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SSMC_UNITY_TORCH_BATCH})
  endif()
endif()
