// An external program on the installed ssmc::core: one environment step, checked.
#include <cmath>
#include <cstdio>
#include <vector>

#include "ssmc/env/ssmc_env.hpp"

int main() {
  ssmc::env::SsmcEnv env(ssmc::default_scenario()), again(ssmc::default_scenario());
  const std::vector<double> obs = env.reset(7), obs_again = again.reset(7);
  const std::vector<double> action{0.5, -0.5, 0.2, 0.0};
  const ssmc::env::SsmcStep step = env.step(action), step_again = again.step(action);
  const bool ok = obs.size() == 34 && obs == obs_again && step.info.slot == 1 &&
                  step.reward == step_again.reward && step.info.secrecy_rate_bps_hz >= 0.0 &&
                  std::isfinite(step.info.energy_j) && step.info.energy_j > 0.0;
  std::printf("consumer: obs %zu, secrecy %.6f bit/s/Hz, energy %.3f J: %s\n", obs.size(),
              step.info.secrecy_rate_bps_hz, step.info.energy_j, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
