#pragma once
// Shared by the DDPG, TD3 and PPO tests: the seeded Pendulum-v1 learning check of the issue (mean
// return over 10 evaluation episodes on fixed seeds after a budget of environment steps) and a
// checkpoint round trip that must resume to the same actions, bit for bit.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ssmc/drl/agent.hpp"
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/factory.hpp"
#include "ssmc/env/pendulum.hpp"
#include "ssmc/random.hpp"
// Catch last: LibTorch may pull in glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

namespace pendulum_check {

using ssmc::drl::Agent;
using ssmc::drl::AgentConfig;

// The settings of the Pendulum checks. Table III's values stay, except the discount: Pendulum's
// standard gamma is 0.99 (Table III's 0.9 is for the ssmc environment's 40-slot episodes).
inline AgentConfig config(const std::string& algorithm) {
  AgentConfig c;
  c.algorithm = algorithm;
  c.seed = 7;
  c.discount = 0.99;
  c.actor_learning_rate = 1e-3;
  c.critic_learning_rate = 1e-3;
  c.replay_capacity = 200000;
  return c;
}

// PPO on Pendulum keeps Table III's gamma = 0.9, lambda = 0.9, clip 0.2 and entropy coefficient
// 0.01 (rl-baselines3-zoo's tuned PPO for Pendulum-v1 also uses gamma 0.9). The learning rate is
// Schulman et al. 2017's MuJoCo Adam step size, 3e-4, decayed linearly to a tenth over the
// check's budget: with a constant 1e-3 the result depended on the seed and on the BLAS kernels
// (seed 7 reached -264 after 200 000 steps on AVX-512, seed 3 fell back to -1081 after -206),
// while 3e-4 with the decay ended between -107 and -122 on seeds 1, 2, 3 and 7 and on the
// AVX2 kernels after 100 000 steps.
inline AgentConfig ppo_config(std::int64_t budget_steps) {
  AgentConfig c = config("ppo");
  c.discount = 0.9;
  c.actor_learning_rate = 3e-4;
  c.critic_learning_rate = 3e-4;
  c.learning_rate_decay_steps = budget_steps;
  return c;
}

struct Episode {
  double reward_sum = 0.0;
  std::vector<double> actions;
};

// One episode of Pendulum on reset seed `seed`; training episodes explore, observe and update.
inline Episode run_episode(Agent& agent, std::uint64_t seed, bool training,
                           std::uint64_t& env_step) {
  ssmc::env::Pendulum env;
  auto observation = env.reset(seed);
  agent.begin_episode(ssmc::derive_seed(seed, "agent_episode"), training);
  Episode episode;
  for (;;) {
    const auto action = agent.act(observation, training);
    auto result = env.step(action);
    episode.reward_sum += result.reward[0];
    episode.actions.insert(episode.actions.end(), action.begin(), action.end());
    if (training) {
      agent.observe({observation, action, result.reward, result.observation, result.terminated,
                     result.truncated});
      agent.maybe_update(++env_step);
    }
    observation = std::move(result.observation);
    if (result.done()) break;
  }
  const std::vector<double> sum{episode.reward_sum};
  agent.end_episode(sum);
  return episode;
}

inline std::uint64_t train_seed(const AgentConfig& c, std::uint64_t episode) {
  return ssmc::derive_seed(static_cast<std::uint64_t>(c.seed), "pendulum_train", episode);
}

// The 10 fixed evaluation seeds, the same for every algorithm.
inline double evaluate(Agent& agent, int episodes = 10) {
  double total = 0.0;
  std::uint64_t unused = 0;
  for (int i = 0; i < episodes; ++i)
    total += run_episode(agent, ssmc::derive_seed(20240601, "pendulum_eval", i), false, unused)
                 .reward_sum;
  return total / episodes;
}

struct Result {
  double mean_return = 0.0;
  double best_mean_return = -1e300;
};

// Trains for `steps` environment steps (whole episodes of 200), evaluating every
// `evaluate_every` steps; mean_return is the evaluation after the last episode.
inline Result train_and_evaluate(const AgentConfig& c, std::uint64_t steps,
                                 std::uint64_t evaluate_every = 0) {
  auto agent = ssmc::drl::make_agent(c, 3, 1, 1);
  std::uint64_t env_step = 0, episode = 0, next_evaluation = evaluate_every;
  Result result;
  while (env_step < steps) {
    run_episode(*agent, train_seed(c, episode++), true, env_step);
    if (evaluate_every > 0 && env_step >= next_evaluation) {
      const double r = evaluate(*agent);
      WARN(c.algorithm << " after " << env_step << " steps: mean evaluation return " << r);
      result.best_mean_return = std::max(result.best_mean_return, r);
      next_evaluation += evaluate_every;
    }
  }
  result.mean_return = evaluate(*agent);
  result.best_mean_return = std::max(result.best_mean_return, result.mean_return);
  return result;
}

// Trains `first` episodes, saves, trains `then` more; a fresh agent loaded from the checkpoint
// must take exactly the same actions in those `then` episodes.
inline void checkpoint_round_trip(const AgentConfig& c, const std::filesystem::path& dir,
                                  int first = 3, int then = 2) {
  std::filesystem::remove_all(dir);
  auto original = ssmc::drl::make_agent(c, 3, 1, 1);
  std::uint64_t env_step = 0;
  for (int e = 0; e < first; ++e) run_episode(*original, train_seed(c, e), true, env_step);
  original->save(dir);
  const std::uint64_t saved_step = env_step;
  std::vector<double> expected;
  for (int e = first; e < first + then; ++e) {
    const auto ep = run_episode(*original, train_seed(c, e), true, env_step);
    expected.insert(expected.end(), ep.actions.begin(), ep.actions.end());
  }
  const double expected_evaluation = evaluate(*original, 2);

  auto resumed = ssmc::drl::make_agent(c, 3, 1, 1);
  resumed->load(dir);
  env_step = saved_step;
  std::vector<double> actual;
  for (int e = first; e < first + then; ++e) {
    const auto ep = run_episode(*resumed, train_seed(c, e), true, env_step);
    actual.insert(actual.end(), ep.actions.begin(), ep.actions.end());
  }
  CHECK(actual == expected);
  CHECK(evaluate(*resumed, 2) == expected_evaluation);

  // Another shape is refused with a clear error.
  auto other = ssmc::drl::make_agent(c, 4, 1, 1);
  CHECK_THROWS_AS(other->load(dir), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace pendulum_check
