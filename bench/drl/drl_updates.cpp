// Gradient updates per second of every registered agent at the paper's sizes (2 hidden layers of
// 128, batch 128) on the ssmc environment's observation and action sizes, and TransSAC's decision
// latency; LibTorch and BLAS pinned to one thread, denormals flushed (threads.hpp). Targets of
// issue 5: SAC update <= 2 ms, TransSAC update <= 10 ms, TransSAC decision <= 100 us.
// Run: build/<dir>/bench/drl/ssmc_bench_drl [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <iostream>

#include "ssmc/drl/factory.hpp"
#include "ssmc/drl/sac.hpp"
#include "ssmc/drl/threads.hpp"
#include "ssmc/drl/training_environment.hpp"
#include "ssmc/random.hpp"

using namespace ssmc::drl;

namespace {

struct Sizes {
  std::size_t observation, action, reward;
};

Sizes ssmc_sizes() {
  static const Sizes sizes = [] {
    AgentConfig config;
    config.keep_in_region = true;
    auto env = make_training_environment("ssmc", "", config);
    return Sizes{env->observation_size(), env->action_size(), env->reward_size()};
  }();
  return sizes;
}

AgentConfig paper_config(const std::string& algorithm, std::int64_t model_dim, std::int64_t window,
                         bool fused_heads = true) {
  AgentConfig c;
  c.sac.fused_heads = fused_heads;
  c.algorithm = algorithm;
  c.warmup_steps = 0;
  c.transsac.model_dim = model_dim;
  c.transsac.window = window;
  c.replay_capacity = 100000;
  return c;
}

// Episodes of 40 random transitions (the ssmc episode length) so windows have real history.
void fill(Agent& agent, const Sizes& s, std::size_t transitions) {
  ssmc::Rng rng(3);
  auto vec = [&](std::size_t n) {
    std::vector<double> v(n);
    for (double& x : v) x = rng.uniform(-1.0, 1.0);
    return v;
  };
  for (std::size_t k = 0; k < transitions; ++k) {
    if (k % 40 == 0) agent.begin_episode(k, true);
    agent.observe(Transition{vec(s.observation), vec(s.action), vec(s.reward), vec(s.observation),
                             false, k % 40 == 39});
    if (k % 40 == 39) agent.end_episode(std::vector<double>(s.reward, 0.0));
  }
}

// One gradient step per iteration (SAC, TransSAC); fused_heads false: the heads on LibTorch
// autograd, as before the fused heads.
void BM_SacGradientStep(benchmark::State& state, std::string algorithm, bool fused_heads) {
  pin_threads();
  const Sizes s = ssmc_sizes();
  auto agent = make_agent(paper_config(algorithm, state.range(0), state.range(1), fused_heads),
                          s.observation, s.action, s.reward);
  fill(*agent, s, 4000);
  auto& sac = dynamic_cast<SacAgent&>(*agent);
  for (auto _ : state) benchmark::DoNotOptimize(sac.gradient_step());
  state.counters["updates_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

// Any agent: one environment step's bookkeeping and whatever updates fall due, per iteration.
void BM_AgentStep(benchmark::State& state, std::string algorithm) {
  pin_threads();
  const Sizes s = ssmc_sizes();
  auto agent = make_agent(paper_config(algorithm, 32, 4), s.observation, s.action, s.reward);
  fill(*agent, s, 4000);
  std::uint64_t step = 4000;
  std::vector<double> obs(s.observation, 0.1), reward(s.reward, 0.0);
  std::size_t gradient_steps = 0;
  for (auto _ : state) {
    const auto action = agent->act(obs, true);
    agent->observe(Transition{obs, action, reward, obs, false, false});
    gradient_steps += agent->maybe_update(++step).gradient_steps;
  }
  state.counters["gradient_steps_per_s"] =
      benchmark::Counter(double(gradient_steps), benchmark::Counter::kIsRate);
}

void BM_Decision(benchmark::State& state, std::string algorithm) {
  pin_threads();
  const Sizes s = ssmc_sizes();
  auto agent = make_agent(paper_config(algorithm, state.range(0), state.range(1)), s.observation,
                          s.action, s.reward);
  std::vector<double> obs(s.observation, 0.1);
  agent->begin_episode(1, false);
  for (auto _ : state) benchmark::DoNotOptimize(agent->act(obs, false));
}

}  // namespace

int main(int argc, char** argv) {
  pin_threads();
  benchmark::RegisterBenchmark("SacGradientStep/sac", BM_SacGradientStep, std::string("sac"), true)
      ->Args({32, 4})
      ->Unit(benchmark::kMillisecond);
  for (const char* name : {"sac", "transsac"})
    benchmark::RegisterBenchmark(fmt::format("SacGradientStep/{}-autograd", name).c_str(),
                                 BM_SacGradientStep, std::string(name), false)
        ->Args({32, 4})
        ->Unit(benchmark::kMillisecond);
  // TransSAC: the d_model x window grid behind the choice in docs/drl.md.
  auto* t = benchmark::RegisterBenchmark("SacGradientStep/transsac", BM_SacGradientStep,
                                         std::string("transsac"), true);
  for (std::int64_t d : {16, 32, 64})
    for (std::int64_t k : {4, 8, 16}) t->Args({d, k});
  t->Unit(benchmark::kMillisecond);
  auto* dec =
      benchmark::RegisterBenchmark("Decision/transsac", BM_Decision, std::string("transsac"));
  for (std::int64_t d : {16, 32, 64})
    for (std::int64_t k : {4, 8, 16}) dec->Args({d, k});
  dec->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Decision/sac", BM_Decision, std::string("sac"))
      ->Args({32, 4})
      ->Unit(benchmark::kMicrosecond);
  for (const std::string& name : algorithm_names())
    benchmark::RegisterBenchmark(("AgentStep/" + name).c_str(), BM_AgentStep, name)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  // The sizes, for bench/drl/compare_pytorch.py's copy of the update (in the JSON "context").
  const Sizes s = ssmc_sizes();
  benchmark::AddCustomContext("observation_size", std::to_string(s.observation));
  benchmark::AddCustomContext("action_size", std::to_string(s.action));
  benchmark::AddCustomContext("reward_size", std::to_string(s.reward));
  std::cerr << fmt::format("BLAS: {}; torch threads {}\n", blas_config(), torch::get_num_threads());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
