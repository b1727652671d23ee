# Gradient-update throughput and decision latency of the deep-RL agents, one thread.
file(GLOB ssmc_drl_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ssmc_bench_drl ${ssmc_drl_bench_sources})
target_link_libraries(ssmc_bench_drl PRIVATE ssmc::drl benchmark::benchmark ssmc_warnings)
ssmc_reuse_torch_pch(ssmc_bench_drl)
