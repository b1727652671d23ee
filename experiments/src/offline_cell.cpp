#include "ssmc/experiments/detail/offline_cell.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "ssmc/experiments/detail/cell_options.hpp"
#include "ssmc/experiments/detail/episode_metrics.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/solvers/registry.hpp"
#include "ssmc/trajectory_io.hpp"

namespace ssmc::experiments::detail {
namespace {

// Index of the point nearest the ideal after min-max normalisation of the minimised objectives.
std::size_t knee(const std::vector<solvers::SolvedPoint>& points) {
  const std::size_t m = points.front().objectives.size();
  std::vector<double> lo(m, std::numeric_limits<double>::infinity()), hi(m, -lo[0]);
  for (const auto& p : points)
    for (std::size_t j = 0; j < m; ++j) {
      lo[j] = std::min(lo[j], p.objectives[j]);
      hi[j] = std::max(hi[j], p.objectives[j]);
    }
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points.size(); ++k) {
    double d = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      const double range = hi[j] - lo[j];
      const double z = range > 0.0 ? (points[k].objectives[j] - lo[j]) / range : 0.0;
      d += z * z;
    }
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

}  // namespace

std::vector<std::string> offline_solver_names() {
  return solvers::solver_names();
}

CellResult run_offline_cell(const Cell& cell) {
  solvers::SolverOptions options;
  read_option(cell, "points", options.points);
  read_option(cell, "budget_evaluations", options.budget_evaluations);
  read_option(cell, "population", options.population);
  read_option(cell, "archive_size", options.archive_size);
  read_option(cell, "penalty_weight", options.penalty_weight);
  read_option(cell, "max_evaluations_per_point", options.max_evaluations_per_point);
  read_option(cell, "relative_tolerance", options.relative_tolerance);
  read_option(cell, "feasibility_tolerance", options.feasibility_tolerance);
  options.seed = cell.seed;
  problem::Ssmcmop mop(cell.scenario, cell.seed);
  bool hover_start = true;
  read_option(cell, "warm_start", hover_start);
  if (hover_start) options.warm_start = mop.hover_decision();
  options.validate();

  // Ipopt's linear solver (Debian's sequential MUMPS) keeps global state and is not safe to run
  // from two threads at once (two concurrent sweeps cells ended the process), so Ipopt cells
  // take turns; every other solver runs in parallel.
  static std::mutex ipopt_mutex;
  std::unique_lock<std::mutex> lock(ipopt_mutex, std::defer_lock);
  if (cell.name.find("ipopt") != std::string::npos) lock.lock();
  const solvers::SolverResult solved = solvers::solve(cell.name, problem::Problem(mop), options);
  if (lock.owns_lock()) lock.unlock();
  const auto front_points = solved.front_points();
  const ReferenceRates reference = reference_rates(cell.scenario, cell.seed);

  CellResult result;
  if (!front_points.empty()) {
    const auto& chosen = front_points[knee(front_points)];
    const EpisodeResult episode =
        replay_decision(cell.scenario, cell.seed, chosen.decision, cell.solver);
    result = episode_result(episode, reference, cell);
  } else {
    result.metrics["optimal_mean_bps_hz"] = reference.optimal_mean_bps_hz;
    result.metrics["non_uav_mean_bps_hz"] = reference.non_uav_mean_bps_hz;
  }
  pareto::Front front = pareto::make_ssmc_front();
  for (const auto& p : front_points) {
    pareto::FrontPoint point;
    point.solver = cell.solver;
    point.scenario = cell.scenario_hash;
    point.seed = cell.seed;
    point.objectives = {-p.objectives[0], p.objectives[1]};  // SSMCMOP minimises -f1
    point.feasible = p.feasible;
    point.weight = p.weight;
    point.extras = {{"label", p.label}};
    front.points.push_back(std::move(point));
  }
  result.front = std::move(front);
  result.metrics["front_size"] = static_cast<double>(front_points.size());
  result.metrics["returned_points"] = static_cast<double>(solved.points.size());
  result.metrics["evaluations"] = static_cast<double>(solved.evaluations);
  return result;
}

}  // namespace ssmc::experiments::detail
