// ssmc.derive_seed: the seeding scheme's stream derivation (lib/include/ssmc/random.hpp), so Python
// code draws the same derived seeds as the C++ tools, e.g. the fixed evaluation seeds
// derive_seed(20250101, "evaluation", k) of docs/drl.md.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ssmc/random.hpp"

namespace ssmc::python {

void bind_random(py::module_& m) {
  m.def(
      "derive_seed",
      [](std::uint64_t seed, const std::string& stream, std::uint64_t index) {
        return derive_seed(seed, stream, index);
      },
      py::arg("seed"), py::arg("stream"), py::arg("index") = 0,
      "The seed of stream (name, index) of `seed`: FNV-1a of the name mixed by splitmix64");
}

}  // namespace ssmc::python
