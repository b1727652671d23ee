#pragma once
// The metrics, curves, one-point front and trajectory of one played episode, shared by every cell
// kind that ends in an environment episode (policies, replayed offline decisions, DRL evaluation).
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "ssmc/episode.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_result.hpp"
#include "ssmc/reference_rates.hpp"

namespace ssmc::experiments::detail {

// Metrics: f1_secrecy_bps_hz, f2_energy_j, reward_secrecy_sum, reward_energy_sum,
// scalarised_return (Eq. 19 at weight_tau_1 = 0.5), slots,
// c5/c6/c7_violations, out_of_region_slots, optimal_mean_bps_hz, non_uav_mean_bps_hz,
// violation_share, hard_violation_slots and feasible (the one feasibility rule, feasibility.hpp).
// Curves: secrecy_per_slot, energy_per_slot. Front: the episode's row (ssmc/played_point.hpp).
CellResult episode_result(const EpisodeResult& episode, const ReferenceRates& reference,
                          const Cell& cell);
// episode_result without the front, for a kind that makes its own (the offline kind: every
// returned point's row).
CellResult episode_record(const EpisodeResult& episode, const ReferenceRates& reference,
                          const Cell& cell);

// The episodes a cell plays: one on its own seed, or, with the option evaluation_seeds = n > 0, n
// episodes on the fixed seeds derive_seed(seed, "evaluation", k) (ssmc/evaluation_seeds.hpp) —
// `ssmc evaluate` is such a cell with seed kEvaluationSeedBase, so it plays the trainer's
// evaluation seeds.
std::vector<std::uint64_t> played_seeds(const Cell& cell, std::size_t evaluation_seed_count);

// episode_result of the first episode, with the front row and the metrics f1_secrecy_bps_hz,
// f2_energy_j, reward_*_sum, scalarised_return (means), slots, c5/c6/c7_violations,
// out_of_region_slots (totals), violation_share, hard_violation_slots and feasible pooled over
// every episode (the one rule judges pooled slots), and metric `episodes`. The row's seed is the
// cell's. Curves and trajectory_csv are the first episode's; episode_trajectories_csv holds one
// per episode. One episode gives exactly episode_result.
CellResult played_result(std::span<const EpisodeResult> episodes, const Cell& cell);

// Times each decision of the wrapped policy (appendix D: decision latency).
class TimedPolicy final : public Policy {
 public:
  explicit TimedPolicy(Policy& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  void begin_episode(const env::SsmcEnv& env, std::uint64_t seed) override {
    inner_.begin_episode(env, seed);
  }
  std::vector<double> act(const env::SsmcEnv& env) override {
    const auto start = std::chrono::steady_clock::now();
    auto action = inner_.act(env);
    seconds_.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return action;
  }
  const std::vector<double>& seconds() const { return seconds_; }

 private:
  Policy& inner_;
  std::vector<double> seconds_;
};

// Metrics latency_median_us, latency_p95_us, latency_max_us of per-decision wall times.
void add_latency(CellResult& result, const std::vector<double>& seconds);

}  // namespace ssmc::experiments::detail
