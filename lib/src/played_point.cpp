#include "ssmc/played_point.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ssmc {

std::string scenario_key(const Scenario& scenario) {
  return scenario_hash(scenario);
}

PlayedPoint judge_played_point(std::span<const EpisodeResult> episodes, const Scenario& scenario,
                               const std::string& solver) {
  if (episodes.empty())
    throw std::invalid_argument(fmt::format(
        "front point of '{}': no episodes were played (episodes must be >= 1)", solver));
  PlayedPoint point;
  point.verdict = episodes_feasibility(episodes, scenario);
  double f1 = 0.0, f2 = 0.0;
  for (const auto& e : episodes) {
    f1 += e.f1_secrecy_bps_hz;
    f2 += e.f2_energy_j;
  }
  const double n = static_cast<double>(episodes.size());
  point.f1_secrecy_bps_hz = f1 / n;
  point.f2_energy_j = f2 / n;
  point.episodes = episodes.size();
  return point;
}

std::vector<std::pair<std::string, std::string>> PlayedPoint::extras() const {
  return {{"violation_share", fmt::format("{:.6g}", verdict.violation_share)},
          {"hard_violation_slots", std::to_string(verdict.counts.hard_violation_slots)},
          {"slots", std::to_string(verdict.counts.slots)},
          {"episodes", std::to_string(episodes)}};
}

}  // namespace ssmc
