// `ssmc scenario defaults|check` and `ssmc simulate` on ssmc::core (commands.hpp).
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "ssmc/episode.hpp"
#include "ssmc/policies.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/trajectory_io.hpp"

namespace ssmc::cli {

void add_core_commands(CLI::App& app) {
  auto* scenario = app.add_subcommand("scenario", "Write or check a scenario file");
  scenario->require_subcommand(1);
  auto* defaults =
      scenario->add_subcommand("defaults", "Print the commented default scenario (TOML)");
  defaults->callback([] { std::cout << to_toml(default_scenario(), true); });
  auto* check = scenario->add_subcommand("check", "Validate a scenario file");
  static std::string check_file;
  check->add_option("FILE", check_file, "scenario file (TOML)")->required();
  check->callback([] {
    const Scenario s = load_scenario(check_file);
    std::cout << fmt::format(
        "{}: ok (scenario \"{}\", hash {}, {} satellite(s), {} UAV(s), {} "
        "Alice(s), {} Eve(s), {} slots)\n",
        check_file, s.name, scenario_hash(s), s.satellites.size(), s.uavs.size(), s.alices.size(),
        s.eves.size(), s.slot_count());
  });

  auto* simulate = app.add_subcommand("simulate", "Run one episode of a scripted policy");
  static std::string scenario_file, policy = "greedy", out_dir;
  static std::uint64_t seed = 1;
  static double violation_probability = PolicyOptions{}.violation_probability;
  simulate->add_option("--scenario", scenario_file, "scenario file (default: embedded defaults)");
  simulate->add_option("--policy", policy, "hover | greedy | random")->capture_default_str();
  simulate->add_option("--seed", seed, "realisation seed")->capture_default_str();
  simulate
      ->add_option("--violation-probability", violation_probability,
                   "hover/greedy: C6/C7 violation probability allowed at the chosen power")
      ->capture_default_str();
  simulate->add_option("--out", out_dir, "output folder for trajectory.csv and summary.json")
      ->required();
  simulate->callback([] {
    const Scenario s = load_scenario_or_default(scenario_file);
    PolicyOptions options;
    options.violation_probability = violation_probability;
    const EpisodeResult e = run_policy_episode(s, policy, seed, options);
    const ReferenceRates ref = reference_rates(s, seed);
    write_episode(out_dir, s, e, ref);
    std::cout << fmt::format(
        "{} seed {}: f1 = {:.4f} bit/s/Hz (optimum {:.4f}, non-UAV {:.4f}), f2 = {:.2f} J/slot, "
        "violations C6 {} C7 {} out-of-region {} -> {}/trajectory.csv, summary.json\n",
        e.policy, seed, e.f1_secrecy_bps_hz, ref.optimal_mean_bps_hz, ref.non_uav_mean_bps_hz,
        e.f2_energy_j, e.c6_violations, e.c7_violations, e.out_of_region_slots, out_dir);
  });
}

}  // namespace ssmc::cli
