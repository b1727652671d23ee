#pragma once
// trajectory.csv (one row per slot, every per-slot quantity of the info record) and
// summary.json of one episode; the format is documented in docs/outputs.md.
#include <filesystem>
#include <string>

#include "ssmc/episode.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc {

std::string trajectory_csv(const EpisodeResult& episode, const ReferenceRates& reference);
std::string summary_json(const Scenario& scenario, const EpisodeResult& episode,
                         const ReferenceRates& reference);
// Writes DIR/trajectory.csv and DIR/summary.json atomically (creating DIR).
void write_episode(const std::filesystem::path& dir, const Scenario& scenario,
                   const EpisodeResult& episode, const ReferenceRates& reference);

}  // namespace ssmc
