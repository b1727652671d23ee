// `ssmc bound` on ssmc::solvers (commands.hpp): the theoretical optimum and the non-UAV secrecy
// rates per slot and their means, and optionally the clairvoyant front into DIR/front.csv.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "commands.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/solvers/clairvoyant_front.hpp"
#include "ssmc/solvers/offline_mode.hpp"
#include "ssmc/solvers/registry.hpp"
#include "ssmc/solvers/ssmcmop_setup.hpp"

namespace ssmc::cli {

using namespace ssmc::solvers;

namespace {

// Every returned point, played on the realised episode (offline_mode.hpp): the solver's own
// objectives on the problem it saw, then f1, f2 and the verdict of the one feasibility rule.
void print_and_write(const std::filesystem::path& dir, const SolverResult& result,
                     const Scenario& scenario, std::uint64_t seed, OfflineMode mode) {
  const pareto::Front front = offline_front(result, scenario, seed, mode);
  std::size_t feasible = 0;
  for (std::size_t k = 0; k < result.points.size(); ++k) {
    const auto& p = result.points[k];
    const auto& row = front.points[k];
    feasible += row.feasible;
    fmt::print(
        "{:<12} {:<16} played: f1={:.6f} bit/s/Hz  f2={:.4f} J  violation_share={}  {}  "
        "(solver: f1={:.6f} violation={:.2e} {} [{}]  it={} ev={} {:.2f}s)\n",
        result.solver, p.label, row.objectives[0], row.objectives[1], *row.extra("violation_share"),
        row.feasible ? "feasible" : "INFEASIBLE", -p.objectives[0], p.constraint_violation,
        p.stats.status, to_string(p.stats.outcome), p.stats.iterations, p.stats.evaluations,
        p.stats.seconds);
  }
  fmt::print("{} ({}): {} points, {} feasible when played, {} evaluations, {:.2f} s\n",
             result.solver, to_string(mode), result.points.size(), feasible, result.evaluations,
             result.seconds);
  std::filesystem::create_directories(dir);
  pareto::write_front_csv(dir / "front.csv", front);
  fmt::print("wrote {}\n", (dir / "front.csv").string());
}

}  // namespace

void add_solvers_commands(CLI::App& app) {
  auto* bound_command = app.add_subcommand(
      "bound", "Print the theoretical optimum and non-UAV secrecy rates of one realisation");
  static std::string bound_scenario_file, clairvoyant_dir;
  static std::uint64_t bound_seed = 1;
  static SolverOptions bound_options;
  bound_command->add_option("--scenario", bound_scenario_file,
                            "scenario file (default: embedded defaults)");
  bound_command->add_option("--seed", bound_seed, "realisation seed")->capture_default_str();
  bound_command->add_option("--clairvoyant-out", clairvoyant_dir,
                            "also compute the clairvoyant front into DIR/front.csv");
  bound_command->add_option("--points", bound_options.points, "points per gradient sweep")
      ->capture_default_str();
  bound_command->callback([] {
    const Scenario scenario = load_scenario_or_default(bound_scenario_file);
    const ReferenceRates rates = reference_rates(scenario, bound_seed);
    fmt::print("slot  optimal_bps_hz  non_uav_bps_hz\n");
    for (std::size_t t = 0; t < rates.optimal_bps_hz.size(); ++t)
      fmt::print("{:>4}  {:>14.6f}  {:>14.6f}\n", t + 1, rates.optimal_bps_hz[t],
                 rates.non_uav_bps_hz[t]);
    fmt::print("mean  {:>14.6f}  {:>14.6f}\n", rates.optimal_mean_bps_hz,
               rates.non_uav_mean_bps_hz);
    if (clairvoyant_dir.empty()) return;
    SolverOptions run_options = bound_options;
    run_options.seed = bound_seed;
    const SsmcmopSetup setup = make_ssmcmop_setup(scenario, bound_seed, run_options);
    const SolverResult front = clairvoyant_front(setup.problem, setup.options);
    print_and_write(clairvoyant_dir, front, scenario, bound_seed, OfflineMode::clairvoyant);
  });
}

}  // namespace ssmc::cli
