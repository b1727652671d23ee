// Update cost of the comparison algorithms at the paper's sizes (2 hidden layers of 128 ReLU
// units, batch 128, Section V-A and Table III), one thread, on the ssmc environment's sizes
// (default scenario: its observation, 4 action entries, 2 objectives).
//   DDPG / TD3: one maybe_update() = one gradient step on a batch of 128 from a full buffer (TD3's
//   actor and targets step every second call, policy delay 2).
//   PPO: one maybe_update() = the whole update of a 2048-step rollout (10 epochs of minibatches of
//   128, i.e. 160 gradient steps); the rollout is refilled outside the timed region. The
//   gradient_steps/s counter gives the cost per minibatch step.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "ssmc/drl/agent.hpp"
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/factory.hpp"
#include "ssmc/drl/threads.hpp"
#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/random.hpp"

namespace {

using ssmc::drl::AgentConfig;

struct Sizes {
  std::size_t observation, action, reward;
};

Sizes ssmc_sizes() {
  const ssmc::env::SsmcEnv env(ssmc::default_scenario());
  return {env.observation_size(), env.action_size(), env.reward_size()};
}

ssmc::drl::Transition random_transition(const Sizes& s, ssmc::Rng& rng,
                                        std::vector<double> observation) {
  ssmc::drl::Transition t;
  t.observation = std::move(observation);
  for (std::size_t i = 0; i < s.action; ++i) t.action.push_back(rng.uniform(-1.0, 1.0));
  for (std::size_t i = 0; i < s.reward; ++i) t.reward.push_back(rng.normal());
  for (std::size_t i = 0; i < s.observation; ++i) t.next_observation.push_back(rng.normal());
  t.truncated = rng.uniform() < 0.025;  // 40-slot episodes
  return t;
}

std::vector<double> random_observation(const Sizes& s, ssmc::Rng& rng) {
  std::vector<double> o(s.observation);
  for (double& x : o) x = rng.normal();
  return o;
}

AgentConfig paper_config(const std::string& algorithm) {
  AgentConfig c;  // Table III: batch 128, kappa 0.005, gamma 0.9; 2 x 128 hidden units
  c.algorithm = algorithm;
  c.actor_learning_rate = 3e-4;
  c.critic_learning_rate = 3e-4;
  c.ppo.minibatch_size = 128;  // PPO's B_z
  c.warmup_steps = 10000;      // the off-policy buffers are filled with this many transitions first
  c.replay_capacity = 100000;
  return c;
}

void BM_OffPolicyUpdate(benchmark::State& state, const std::string& algorithm) {
  ssmc::drl::pin_threads();
  const Sizes s = ssmc_sizes();
  auto agent = ssmc::drl::make_agent(paper_config(algorithm), s.observation, s.action, s.reward);
  ssmc::Rng rng(1);
  agent->begin_episode(1, true);
  std::uint64_t step = 0, gradient_steps = 0;
  for (int i = 0; i < 10000; ++i) {
    agent->observe(random_transition(s, rng, random_observation(s, rng)));
    agent->maybe_update(++step);  // warm-up: no gradient step yet
  }
  for (auto _ : state) gradient_steps += agent->maybe_update(++step).gradient_steps;
  state.counters["gradient_steps/s"] =
      benchmark::Counter(static_cast<double>(gradient_steps), benchmark::Counter::kIsRate);
}

void BM_PpoUpdate(benchmark::State& state) {
  ssmc::drl::pin_threads();
  const Sizes s = ssmc_sizes();
  const AgentConfig c = paper_config("ppo");
  auto agent = ssmc::drl::make_agent(c, s.observation, s.action, s.reward);
  ssmc::Rng rng(2);
  std::uint64_t step = 0, gradient_steps = 0;
  agent->begin_episode(1, true);
  for (auto _ : state) {
    state.PauseTiming();
    for (std::int64_t i = 0; i + 1 < c.ppo.rollout_steps; ++i) {
      auto observation = random_observation(s, rng);
      agent->act(observation, true);
      agent->observe(random_transition(s, rng, std::move(observation)));
      agent->maybe_update(++step);
    }
    auto observation = random_observation(s, rng);
    agent->act(observation, true);
    agent->observe(random_transition(s, rng, std::move(observation)));
    state.ResumeTiming();
    gradient_steps += agent->maybe_update(++step).gradient_steps;
  }
  state.counters["gradient_steps/s"] =
      benchmark::Counter(static_cast<double>(gradient_steps), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_OffPolicyUpdate, ddpg, std::string("ddpg"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OffPolicyUpdate, td3, std::string("td3"))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PpoUpdate)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
