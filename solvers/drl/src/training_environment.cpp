#include "ssmc/drl/training_environment.hpp"

#include <stdexcept>

#include "ssmc/env/pendulum.hpp"
#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::drl {

namespace {
class SsmcTrainingEnvironment final : public TrainingEnvironment {
 public:
  SsmcTrainingEnvironment(Scenario scenario, bool keep_in_region)
      : env_(std::move(scenario)), keep_in_region_(keep_in_region) {}
  std::string name() const override { return "ssmc"; }
  std::size_t observation_size() const override { return env_.observation_size(); }
  std::size_t action_size() const override { return env_.action_size(); }
  std::size_t reward_size() const override { return env_.reward_size(); }
  std::size_t max_episode_steps() const override { return env_.max_episode_steps(); }
  std::vector<double> reset(std::uint64_t seed) override { return env_.reset(seed); }
  TrainingStep step(std::span<const double> action) override {
    env::SsmcStep s = keep_in_region_ ? env_.step(env_.keep_in_region(action)) : env_.step(action);
    const std::vector<double> metrics = {s.info.secrecy_rate_bps_hz, s.info.energy_j,
                                         s.info.any_violation() ? 1.0 : 0.0};
    return {static_cast<env::StepResult&&>(std::move(s)), metrics};
  }
  // Episode means of the first two are f1 and f2 of the front (pareto/front.hpp,
  // make_ssmc_front); the third is the share of slots with C5-C7 violated or a clipped move.
  std::vector<std::string> metric_names() const override {
    return {"f1_secrecy_bps_hz", "f2_energy_j", "violation_share"};
  }

 private:
  env::SsmcEnv env_;
  bool keep_in_region_;
};
}  // namespace

std::unique_ptr<TrainingEnvironment> make_training_environment(const std::string& name,
                                                               const std::string& scenario_path,
                                                               bool keep_in_region) {
  if (name == "pendulum")
    return std::make_unique<GenericTrainingEnvironment<env::Pendulum>>("pendulum", env::Pendulum{});
  if (name == "ssmc")
    return std::make_unique<SsmcTrainingEnvironment>(load_scenario_or_default(scenario_path),
                                                     keep_in_region);
  throw std::invalid_argument("--env " + name + ": must be ssmc or pendulum");
}

std::unique_ptr<TrainingEnvironment> make_ssmc_training_environment(Scenario scenario,
                                                                    bool keep_in_region) {
  return std::make_unique<SsmcTrainingEnvironment>(std::move(scenario), keep_in_region);
}

}  // namespace ssmc::drl
