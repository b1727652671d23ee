#include "ssmc/experiments/detail/episode_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "ssmc/evaluation_seeds.hpp"
#include "ssmc/feasibility.hpp"
#include "ssmc/played_point.hpp"
#include "ssmc/trajectory_io.hpp"

namespace ssmc::experiments::detail {

CellResult episode_record(const EpisodeResult& episode, const ReferenceRates& reference,
                          const Cell& cell) {
  CellResult r;
  r.metrics["f1_secrecy_bps_hz"] = episode.f1_secrecy_bps_hz;
  r.metrics["f2_energy_j"] = episode.f2_energy_j;
  r.metrics["reward_secrecy_sum"] = episode.reward_sum.at(0);
  r.metrics["reward_energy_sum"] = episode.reward_sum.at(1);
  // Eq. 19 at the reference weight (docs/model.md); the drl kind overwrites both with its own.
  r.metrics["weight_tau_1"] = 0.5;
  r.metrics["scalarised_return"] = 0.5 * episode.reward_sum.at(0) + 0.5 * episode.reward_sum.at(1);
  r.metrics["slots"] = static_cast<double>(episode.slots.size());
  r.metrics["c5_violations"] = static_cast<double>(episode.c5_violations);
  r.metrics["c6_violations"] = static_cast<double>(episode.c6_violations);
  r.metrics["c7_violations"] = static_cast<double>(episode.c7_violations);
  r.metrics["out_of_region_slots"] = static_cast<double>(episode.out_of_region_slots);
  r.metrics["optimal_mean_bps_hz"] = reference.optimal_mean_bps_hz;
  r.metrics["non_uav_mean_bps_hz"] = reference.non_uav_mean_bps_hz;

  Curve secrecy{"secrecy_per_slot", "slot", {}, {}};
  Curve energy{"energy_per_slot", "slot", {}, {}};
  for (const auto& slot : episode.slots) {
    secrecy.x.push_back(static_cast<double>(slot.slot));
    secrecy.y.push_back(slot.secrecy_rate_bps_hz);
    energy.x.push_back(static_cast<double>(slot.slot));
    energy.y.push_back(slot.energy_j);
  }
  r.curves.push_back(std::move(secrecy));
  r.curves.push_back(std::move(energy));

  const Feasibility verdict = episode_feasibility(episode, cell.scenario);
  r.metrics["violation_share"] = verdict.violation_share;
  r.metrics["hard_violation_slots"] = static_cast<double>(verdict.counts.hard_violation_slots);
  r.metrics["feasible"] = verdict.feasible ? 1.0 : 0.0;
  r.trajectory_csv = trajectory_csv(episode, reference);
  return r;
}

CellResult episode_result(const EpisodeResult& episode, const ReferenceRates& reference,
                          const Cell& cell) {
  CellResult r = episode_record(episode, reference, cell);
  pareto::Front front = pareto::make_ssmc_front();
  front.points.push_back(played_front_point<pareto::FrontPoint>(
      {&episode, 1}, cell.scenario, cell.scenario_hash, cell.solver, cell.seed));
  r.front = std::move(front);
  return r;
}

std::vector<std::uint64_t> played_seeds(const Cell& cell, std::size_t evaluation_seed_count) {
  if (evaluation_seed_count == 0) return {cell.seed};
  return evaluation_seeds(evaluation_seed_count, cell.seed);
}

CellResult played_result(std::span<const EpisodeResult> episodes, const Cell& cell) {
  if (episodes.empty())
    throw std::invalid_argument(
        fmt::format("{}: solver '{}': no episodes were played", cell.experiment, cell.solver));
  CellResult r =
      episode_result(episodes.front(), reference_rates(cell.scenario, episodes.front().seed), cell);
  if (episodes.size() == 1) return r;
  const double n = static_cast<double>(episodes.size());
  double reward_secrecy = 0.0, reward_energy = 0.0, c5 = 0.0, c6 = 0.0, c7 = 0.0, out = 0.0;
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    const EpisodeResult& e = episodes[k];
    reward_secrecy += e.reward_sum.at(0) / n;
    reward_energy += e.reward_sum.at(1) / n;
    c5 += static_cast<double>(e.c5_violations);
    c6 += static_cast<double>(e.c6_violations);
    c7 += static_cast<double>(e.c7_violations);
    out += static_cast<double>(e.out_of_region_slots);
    r.episode_trajectories_csv.push_back(trajectory_csv(e, reference_rates(cell.scenario, e.seed)));
  }
  pareto::FrontPoint row = played_front_point<pareto::FrontPoint>(
      episodes, cell.scenario, cell.scenario_hash, cell.solver, cell.seed);
  const Feasibility verdict = episodes_feasibility(episodes, cell.scenario);
  r.metrics["f1_secrecy_bps_hz"] = row.objectives[0];
  r.metrics["f2_energy_j"] = row.objectives[1];
  r.metrics["reward_secrecy_sum"] = reward_secrecy;
  r.metrics["reward_energy_sum"] = reward_energy;
  r.metrics["scalarised_return"] = 0.5 * reward_secrecy + 0.5 * reward_energy;
  r.metrics["slots"] = static_cast<double>(verdict.counts.slots);
  r.metrics["c5_violations"] = c5;
  r.metrics["c6_violations"] = c6;
  r.metrics["c7_violations"] = c7;
  r.metrics["out_of_region_slots"] = out;
  r.metrics["violation_share"] = verdict.violation_share;
  r.metrics["hard_violation_slots"] = static_cast<double>(verdict.counts.hard_violation_slots);
  r.metrics["feasible"] = verdict.feasible ? 1.0 : 0.0;
  r.metrics["episodes"] = n;
  r.front->points.front() = std::move(row);
  return r;
}

void add_latency(CellResult& result, const std::vector<double>& seconds) {
  if (seconds.empty()) return;
  std::vector<double> us;
  for (double s : seconds) us.push_back(s * 1e6);
  std::sort(us.begin(), us.end());
  auto at = [&](double p) {
    return us[static_cast<std::size_t>(std::ceil(p * static_cast<double>(us.size())) - 1)];
  };
  result.metrics["latency_median_us"] = at(0.5);
  result.metrics["latency_p95_us"] = at(0.95);
  result.metrics["latency_max_us"] = us.back();
}

}  // namespace ssmc::experiments::detail
