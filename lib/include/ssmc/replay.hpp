#pragma once
// Replaying a decision vector: an offline solution (the SSMCMOP layout, problem/ssmcmop.hpp) played
// through the environment of the same (scenario, seed), so that it is judged as every played
// episode is (feasibility.hpp, played_point.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "ssmc/episode.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc {

// Plays a decision vector in the SSMCMOP layout through the environment of the same (scenario,
// seed): per slot the displacement to the next position and its power. Moves beyond the speed
// limits are clipped by the environment (and then differ from the decision vector).
EpisodeResult replay_decision(const Scenario& scenario, std::uint64_t seed,
                              const std::vector<double>& decision, const std::string& label);

}  // namespace ssmc
