#include "ssmc/drl/training_environment.hpp"

#include <stdexcept>

#include "ssmc/env/pendulum.hpp"
#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::drl {

namespace {
class SsmcTrainingEnvironment final : public TrainingEnvironment {
 public:
  SsmcTrainingEnvironment(Scenario scenario, const AgentConfig& config)
      : env_(std::move(scenario)),
        keep_in_region_(config.keep_in_region),
        energy_shaping_(config.energy_shaping),
        discount_(config.discount) {}
  std::string name() const override { return "ssmc"; }
  std::size_t observation_size() const override { return env_.observation_size(); }
  std::size_t action_size() const override { return env_.action_size(); }
  std::size_t reward_size() const override { return env_.reward_size(); }
  std::size_t max_episode_steps() const override { return env_.max_episode_steps(); }
  std::vector<double> reset(std::uint64_t seed) override { return env_.reset(seed); }
  TrainingStep step(std::span<const double> action) override {
    env::SsmcStep s = keep_in_region_ ? env_.step(env_.keep_in_region(action)) : env_.step(action);
    std::vector<double> metrics = {s.info.secrecy_rate_bps_hz, s.info.energy_j,
                                   s.info.any_violation() ? 1.0 : 0.0};
    std::vector<double> learning;
    if (energy_shaping_) {
      // Phi(s') - Phi(s) -> gamma Phi(s') - Phi(s): the energy reward (-mu2 E) gains
      // mu2 (1 - gamma) Phi(s').
      learning = s.reward;
      learning[1] +=
          env_.scenario().reward.energy_scale * (1.0 - discount_) * stored_energy_j(s.info);
    }
    return {static_cast<env::StepResult&&>(std::move(s)), std::move(metrics), std::move(learning)};
  }
  // Episode means of the first two are f1 and f2 of the front (pareto/front.hpp,
  // make_ssmc_front); the third is the share of slots with C5-C7 violated or a clipped move.
  std::vector<std::string> metric_names() const override {
    return {"f1_secrecy_bps_hz", "f2_energy_j", "violation_share"};
  }

 private:
  // Kinetic energy of the slot's flight and potential energy above z_min after it, J, all UAVs.
  double stored_energy_j(const env::SlotInfo& info) const {
    const Scenario& sc = env_.scenario();
    double sum = 0.0;
    for (std::size_t u = 0; u < info.uav_position.size(); ++u) {
      const double v2 = info.uav_horizontal_speed_mps[u] * info.uav_horizontal_speed_mps[u] +
                        info.uav_vertical_speed_mps[u] * info.uav_vertical_speed_mps[u];
      sum += 0.5 * sc.uav.mass_kg * v2 +
             sc.uav.mass_kg * sc.uav.gravity_mps2 * (info.uav_position[u].z() - sc.region.z_min_m);
    }
    return sum;
  }

  env::SsmcEnv env_;
  bool keep_in_region_;
  bool energy_shaping_;
  double discount_;
};
}  // namespace

std::unique_ptr<TrainingEnvironment> make_training_environment(const std::string& name,
                                                               const std::string& scenario_path,
                                                               const AgentConfig& config) {
  if (name == "pendulum")
    return std::make_unique<GenericTrainingEnvironment<env::Pendulum>>("pendulum", env::Pendulum{});
  if (name == "ssmc")
    return std::make_unique<SsmcTrainingEnvironment>(load_scenario_or_default(scenario_path),
                                                     config);
  throw std::invalid_argument("--env " + name + ": must be ssmc or pendulum");
}

std::unique_ptr<TrainingEnvironment> make_ssmc_training_environment(Scenario scenario,
                                                                    const AgentConfig& config) {
  return std::make_unique<SsmcTrainingEnvironment>(std::move(scenario), config);
}

}  // namespace ssmc::drl
