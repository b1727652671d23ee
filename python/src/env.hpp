#pragma once
// ssmc.Env: the C++ environment (lib/include/ssmc/env/ssmc_env.hpp) with Gymnasium's calling
// conventions. Shared by env.cpp (the binding), episode.cpp (scripted policies act on it) and
// bench.cpp.
#include <array>
#include <cstdint>
#include <optional>

#include "bindings.hpp"
#include "ssmc/env/ssmc_env.hpp"

namespace ssmc::python {

class PyEnv {
 public:
  // full_info: every field of the slot record in step's info, not only the main ones.
  PyEnv(Scenario scenario, std::optional<std::array<double, 2>> reward_weights, bool full_info);

  // Gymnasium's reset: the episode of `seed`; without one the next seed of this Env (the last
  // seed plus one, or a random seed before any was given).
  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& options);
  py::tuple step(const py::handle& action);

  env::SsmcEnv& env() { return env_; }
  const env::SsmcEnv& env() const { return env_; }
  const std::optional<std::array<double, 2>>& reward_weights() const { return weights_; }
  std::optional<std::uint64_t> episode_seed() const { return seed_; }
  bool full_info() const { return full_info_; }

 private:
  env::SsmcEnv env_;
  std::optional<std::array<double, 2>> weights_;
  std::optional<std::uint64_t> seed_;  // of the episode being played
  bool full_info_;
};

// The info dict of one slot (docs/python.md lists the keys): the slot, secrecy rate, energy, reward
// vector, interference at each receiver, violations, positions and powers; with `full`, every
// other field of env::SlotInfo too (rates, margins, speeds, satellite, distances): each array is
// one more Python object made per step.
py::dict slot_info_dict(const env::SlotInfo& info, bool full);

// Throws std::invalid_argument unless both weights are finite.
std::optional<std::array<double, 2>> checked_weights(
    const std::optional<std::array<double, 2>>& weights);

}  // namespace ssmc::python
