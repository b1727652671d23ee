#pragma once
// Type erasure of ssmc::env::Environment for the trainer, the CLI and the benchmarks, so the train
// loop is compiled once. Besides the vector reward, an environment may report per-step metrics
// that the trainer averages per episode: the ssmc environment reports the paper's objectives,
// f1 (secrecy rate, bit/s/Hz) and f2 (UAV energy, J), per slot.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ssmc/drl/agent_config.hpp"
#include "ssmc/env/environment.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::drl {

struct TrainingStep {
  env::StepResult result;       // the MDP's reward: returns, evaluations and the MAB use it
  std::vector<double> metrics;  // metric_names().size() entries
  // What the agent learns from when it differs from result.reward (energy_shaping); empty
  // otherwise.
  std::vector<double> learning_reward;
  const std::vector<double>& reward_to_learn() const {
    return learning_reward.empty() ? result.reward : learning_reward;
  }
};

class TrainingEnvironment {
 public:
  virtual ~TrainingEnvironment() = default;
  virtual std::string name() const = 0;
  virtual std::size_t observation_size() const = 0;
  virtual std::size_t action_size() const = 0;
  virtual std::size_t reward_size() const = 0;
  virtual std::size_t max_episode_steps() const = 0;
  virtual std::vector<double> reset(std::uint64_t seed) = 0;
  virtual TrainingStep step(std::span<const double> action) = 0;
  virtual std::vector<std::string> metric_names() const { return {}; }
};

// Any Environment without metrics.
template <env::Environment E>
class GenericTrainingEnvironment final : public TrainingEnvironment {
 public:
  GenericTrainingEnvironment(std::string name, E environment)
      : name_(std::move(name)), env_(std::move(environment)) {}
  std::string name() const override { return name_; }
  std::size_t observation_size() const override { return env_.observation_size(); }
  std::size_t action_size() const override { return env_.action_size(); }
  std::size_t reward_size() const override { return env_.reward_size(); }
  std::size_t max_episode_steps() const override { return env_.max_episode_steps(); }
  std::vector<double> reset(std::uint64_t seed) override { return env_.reset(seed); }
  TrainingStep step(std::span<const double> action) override { return {env_.step(action), {}, {}}; }

 private:
  std::string name_;
  E env_;
};

// "pendulum" (Gymnasium Pendulum-v1) or "ssmc" (the paper's MDP on `scenario_path`, the default
// scenario when empty). Of the agent's configuration the ssmc environment reads:
// - keep_in_region: each action passes through SsmcEnv::keep_in_region before its step;
// - energy_shaping: the learning reward of the energy objective swaps the UAV's kinetic and
//   potential energy change of Eq. 11, Phi(s') - Phi(s), for its discount-consistent form
//   gamma Phi(s') - Phi(s) (potential-based shaping, Ng et al. 1999), with
//   Phi = 1/2 m v_f^2 + m g (z - z_min) summed over the UAVs and gamma = `discount`. The MDP's
//   reward (result.reward) is unchanged; see energy_shaping in agent_config.hpp.
// Pendulum ignores both. Throws std::invalid_argument for another name.
std::unique_ptr<TrainingEnvironment> make_training_environment(const std::string& name,
                                                               const std::string& scenario_path,
                                                               const AgentConfig& config);
// The ssmc environment on a scenario already in memory (sweeps, which hold their grid points).
std::unique_ptr<TrainingEnvironment> make_ssmc_training_environment(Scenario scenario,
                                                                    const AgentConfig& config);

}  // namespace ssmc::drl
