// The C++ side of bench/python_env.py: the environment stepped by a C++ loop in this process, so
// the Python overhead of ssmc.Env.step is measured against the same build and machine.
#include <chrono>

#include "bindings.hpp"
#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/random.hpp"

namespace ssmc::python {

void bind_bench(py::module_& m) {
  m.def(
      "_bench_cpp_steps",
      [](const py::object& scenario, std::size_t steps, std::uint64_t seed) {
        env::SsmcEnv env(scenario_from(scenario));
        Rng rng(derive_seed(seed, "bench-actions"));
        std::vector<double> action(env.action_size());
        py::gil_scoped_release release;
        std::uint64_t episode = seed;
        env.reset(episode);
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t k = 0; k < steps; ++k) {
          for (double& a : action) a = rng.uniform(-1.0, 1.0);
          if (env.step(action).done()) env.reset(++episode);
        }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      },
      py::arg("scenario"), py::arg("steps"), py::arg("seed") = 1,
      "Seconds that `steps` C++ steps with uniform random actions take (resets included)");
}

}  // namespace ssmc::python
