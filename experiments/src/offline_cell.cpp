#include "ssmc/experiments/detail/offline_cell.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "ssmc/experiments/detail/cell_options.hpp"
#include "ssmc/experiments/detail/episode_metrics.hpp"
#include "ssmc/option_reader.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/solvers/offline_mode.hpp"
#include "ssmc/solvers/registry.hpp"
#include "ssmc/solvers/ssmcmop_setup.hpp"
#include "ssmc/trajectory_io.hpp"

namespace ssmc::experiments::detail {
namespace {

// Index of the feasible row nearest the ideal after min-max normalisation (f1 maximised, f2
// minimised); npos when no row is feasible.
std::size_t knee(const pareto::Front& front) {
  std::vector<std::size_t> feasible;
  for (std::size_t k = 0; k < front.points.size(); ++k)
    if (front.points[k].feasible) feasible.push_back(k);
  if (feasible.empty()) return std::string::npos;
  auto minimised = [&](std::size_t k, std::size_t j) {
    const double v = front.points[k].objectives[j];
    return j == 0 ? -v : v;
  };
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (std::size_t k : feasible)
    for (std::size_t j = 0; j < 2; ++j) {
      lo[j] = std::min(lo[j], minimised(k, j));
      hi[j] = std::max(hi[j], minimised(k, j));
    }
  std::size_t best = feasible.front();
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k : feasible) {
    double d = 0.0;
    for (std::size_t j = 0; j < 2; ++j) {
      const double range = hi[j] - lo[j];
      const double z = range > 0.0 ? (minimised(k, j) - lo[j]) / range : 0.0;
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

void OfflineCellOptions::describe(FieldList& f) {
  solver.describe(f);
  f.text("mode", mode,
         "clairvoyant (the realised sea known in advance) or planned (the nominal sea, played on "
         "the realised one)",
         {"clairvoyant", "planned"});
  f.text("hessian", hessian,
         "Ipopt: exact (the problem's Lagrangian Hessian) or limited-memory (L-BFGS)",
         {"exact", "limited-memory"});
  f.flag("warm_start", warm_start, "start from the setup's warm start (ssmc solve's)");
}

OfflineCellOptions offline_cell_options(const Cell& cell) {
  return read_cell_options<OfflineCellOptions>(cell);
}

std::vector<OptionSpec> offline_option_specs() {
  return option_specs<OfflineCellOptions>();
}

std::string offline_option_tables() {
  return option_table<OfflineCellOptions>();
}

void check_offline_cell(const Cell& cell) {
  const OfflineCellOptions options = offline_cell_options(cell);
  try {
    options.solver.validate();  // the rules between fields (budget >= population)
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        fmt::format("{}: solver '{}': {}", cell.experiment, cell.solver, e.what()));
  }
}

CellResult run_offline_cell(const Cell& cell) {
  const OfflineCellOptions read = offline_cell_options(cell);
  const solvers::OfflineMode mode = solvers::parse_offline_mode(read.mode);
  solvers::SolverOptions options = read.solver;
  options.hessian = solvers::parse_hessian_choice(read.hessian);
  options.seed = cell.seed;
  const bool warm_start = read.warm_start;
  solvers::SsmcmopSetup setup =
      solvers::make_ssmcmop_setup(cell.scenario, cell.seed, options, mode);
  if (!warm_start) setup.options.warm_start.clear();
  setup.options.validate();

  // Solvers that are not thread-safe (Ipopt: Debian's sequential MUMPS keeps global state; two
  // concurrent cells ended the process) take turns; every other solver runs in parallel.
  const solvers::SolverEntry& entry = solvers::find_solver(cell.name);
  static std::mutex not_thread_safe;
  std::unique_lock<std::mutex> lock(not_thread_safe, std::defer_lock);
  if (!entry.thread_safe) lock.lock();
  const solvers::SolverResult solved =
      solvers::solve(cell.name, problem::Problem(setup.problem), setup.options);
  if (lock.owns_lock()) lock.unlock();

  std::vector<EpisodeResult> played;
  pareto::Front front = solvers::offline_front(solved, cell.scenario, cell.seed, mode, &played);
  for (auto& row : front.points) row.solver = cell.solver;
  // Clairvoyant, the problem holds the realisation of the seed (offline_problem): no second draw.
  const ReferenceRates reference = mode == solvers::OfflineMode::clairvoyant
                                       ? reference_rates(cell.scenario, setup.problem.realisation())
                                       : reference_rates(cell.scenario, cell.seed);

  CellResult result;
  std::size_t feasible = 0;
  for (const auto& row : front.points) feasible += row.feasible;
  if (const std::size_t k = knee(front); k != std::string::npos) {
    result = episode_record(played[k], reference, cell);
  } else {
    result.metrics["optimal_mean_bps_hz"] = reference.optimal_mean_bps_hz;
    result.metrics["non_uav_mean_bps_hz"] = reference.non_uav_mean_bps_hz;
  }
  result.front = std::move(front);
  result.metrics["offline_mode_planned"] = mode == solvers::OfflineMode::planned ? 1.0 : 0.0;
  result.metrics["front_size"] = static_cast<double>(feasible);
  result.metrics["returned_points"] = static_cast<double>(solved.points.size());
  result.metrics["evaluations"] = static_cast<double>(solved.evaluations);
  return result;
}

}  // namespace ssmc::experiments::detail
