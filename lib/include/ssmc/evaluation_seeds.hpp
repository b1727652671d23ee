#pragma once
// The fixed episode seeds on which methods are judged, the same for every method and run: the
// trainer evaluates agents on them, `ssmc evaluate` plays any method of the registry on them, and
// the best snapshot of a training run is chosen on a stream of its own, so that the episodes which
// report a snapshot are not those that chose it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ssmc/random.hpp"

namespace ssmc {

inline constexpr std::uint64_t kEvaluationSeedBase = 20250101;

// derive_seed(base, "evaluation", k) for k < count.
inline std::vector<std::uint64_t> evaluation_seeds(std::size_t count,
                                                   std::uint64_t base = kEvaluationSeedBase) {
  std::vector<std::uint64_t> seeds(count);
  for (std::size_t k = 0; k < count; ++k) seeds[k] = derive_seed(base, "evaluation", k);
  return seeds;
}

// derive_seed(base, "validation", k) for k < count.
inline std::vector<std::uint64_t> validation_seeds(std::size_t count,
                                                   std::uint64_t base = kEvaluationSeedBase) {
  std::vector<std::uint64_t> seeds(count);
  for (std::size_t k = 0; k < count; ++k) seeds[k] = derive_seed(base, "validation", k);
  return seeds;
}

}  // namespace ssmc
