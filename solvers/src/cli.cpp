#include "ssmc/solvers/cli.hpp"

#include <fmt/core.h>
#include <cmath>
#include <filesystem>
#include <string>

#include "ssmc/reference_rates.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/solvers/clairvoyant_front.hpp"
#include "ssmc/solvers/registry.hpp"
#include "ssmc/solvers/ssmcmop_setup.hpp"

namespace ssmc::solvers {

namespace {

std::string known_solvers() {
  std::string text;
  for (const auto& name : solver_names()) text += (text.empty() ? "" : "|") + name;
  return text;
}

void print_points(const SolverResult& result) {
  for (const auto& p : result.points)
    fmt::print(
        "{:<12} {:<16} f1={:.6f} bit/s/Hz  f2={:.4f} J  violation={:.2e} {}  {}  it={} "
        "ev={} {:.2f}s\n",
        result.solver, p.label, -p.objectives[0], p.objectives[1], p.constraint_violation,
        p.feasible ? "feasible" : "INFEASIBLE", p.stats.status, p.stats.iterations,
        p.stats.evaluations, p.stats.seconds);
  fmt::print("{}: {} points, {} feasible and non-dominated, {} evaluations, {:.2f} s\n",
             result.solver, result.points.size(), result.front_points().size(), result.evaluations,
             result.seconds);
}

void write_front(const std::filesystem::path& dir, const SolverResult& result,
                 const Scenario& scenario, std::uint64_t seed) {
  std::filesystem::create_directories(dir);
  pareto::write_front_csv(dir / "front.csv", to_ssmc_front(result, scenario.name, seed));
  fmt::print("wrote {}\n", (dir / "front.csv").string());
}

}  // namespace

void add_cli(CLI::App& app) {
  auto* solve_command =
      app.add_subcommand("solve", "Solve the SSMCMOP of one realisation with an offline solver");
  static std::string solver, scenario_file, out_dir;
  static std::uint64_t seed = 1;
  static SolverOptions options;
  solve_command->add_option("--solver", solver, known_solvers())->required();
  solve_command->add_option("--scenario", scenario_file,
                            "scenario file (default: embedded defaults)");
  solve_command->add_option("--seed", seed, "realisation seed")->capture_default_str();
  solve_command->add_option("--points", options.points, "points of a gradient sweep")
      ->capture_default_str();
  solve_command
      ->add_option("--budget", options.budget_evaluations,
                   "evaluations of a swarm/evolutionary run")
      ->capture_default_str();
  solve_command->add_option("--population", options.population, "swarm/population size")
      ->capture_default_str();
  solve_command
      ->add_option("--max-iterations", options.max_evaluations_per_point,
                   "per point of a sweep: Ipopt max_iter, NLopt maxeval")
      ->capture_default_str();
  solve_command->add_option("--out", out_dir, "output folder for front.csv")->required();
  solve_command->callback([] {
    find_solver(solver);  // refuse an unknown name before any work
    const Scenario scenario = load_scenario_or_default(scenario_file);
    SolverOptions run_options = options;
    run_options.seed = seed;
    const SsmcmopSetup setup = make_ssmcmop_setup(scenario, seed, run_options);
    fmt::print(
        "greedy baseline: f1={:.6f} bit/s/Hz  f2={:.4f} J (normalisation of the weighted "
        "sum)\n",
        setup.greedy.f1_secrecy_bps_hz, setup.greedy.f2_energy_j);
    const SolverResult result = solve(solver, setup.problem, setup.options);
    print_points(result);
    write_front(out_dir, result, scenario, seed);
  });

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
    print_points(front);
    write_front(clairvoyant_dir, front, scenario, bound_seed);
  });
}

}  // namespace ssmc::solvers
