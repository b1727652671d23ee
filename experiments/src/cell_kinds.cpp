#include "ssmc/experiments/cell_kinds.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "ssmc/episode.hpp"
#include "ssmc/experiments/detail/cell_options.hpp"
#include "ssmc/experiments/detail/drl_cell_options.hpp"
#include "ssmc/experiments/detail/episode_metrics.hpp"
#include "ssmc/policies.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/trajectory_io.hpp"
#include "ssmc/uav_energy.hpp"

#if SSMC_EXPERIMENTS_WITH_SOLVERS
#include "ssmc/experiments/detail/offline_cell.hpp"
#endif
#if SSMC_EXPERIMENTS_WITH_DRL
#include "ssmc/experiments/detail/drl_cell.hpp"
#endif

namespace ssmc::experiments {
namespace {

// The policy kind's options: the policy's own (PolicyOptions::describe) and the episodes it plays.
struct PolicyCellOptions {
  PolicyOptions policy;
  std::size_t evaluation_seeds = 0;
  void describe(FieldList& f) {
    policy.describe(f);
    f.count("evaluation_seeds", evaluation_seeds,
            "0: one episode on the cell's seed; n: the row pools n episodes on the seeds "
            "derive_seed(seed, \"evaluation\", k)");
  }
};

CellResult run_policy_cell(const Cell& cell) {
  const auto options = detail::read_cell_options<PolicyCellOptions>(cell);
  env::SsmcEnv env(cell.scenario);
  const std::unique_ptr<Policy> inner = make_policy(cell.name, options.policy);
  detail::TimedPolicy policy(*inner);
  std::vector<EpisodeResult> episodes;
  for (const std::uint64_t seed : detail::played_seeds(cell, options.evaluation_seeds))
    episodes.push_back(run_episode(env, policy, seed));
  CellResult result = detail::played_result(episodes, cell);
  detail::add_latency(result, policy.seconds());
  return result;
}

void check_policy_cell(const Cell& cell) {
  const auto options = detail::read_cell_options<PolicyCellOptions>(cell);
  PolicyOptions policy = options.policy;
  try {
    check_ranges(policy, "policy");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        fmt::format("{}: solver '{}': {}", cell.experiment, cell.solver, e.what()));
  }
}

CellResult run_reference_cell(const Cell& cell) {
  const ReferenceRates reference = reference_rates(cell.scenario, cell.seed);
  const bool optimal = cell.name == "optimal";
  const auto& per_slot = optimal ? reference.optimal_bps_hz : reference.non_uav_bps_hz;
  CellResult result;
  result.metrics["f1_secrecy_bps_hz"] =
      optimal ? reference.optimal_mean_bps_hz : reference.non_uav_mean_bps_hz;
  result.metrics["slots"] = static_cast<double>(per_slot.size());
  Curve curve{"secrecy_per_slot", "slot", {}, per_slot};
  for (std::size_t t = 0; t < per_slot.size(); ++t) curve.x.push_back(static_cast<double>(t + 1));
  result.curves.push_back(std::move(curve));
  return result;
}

std::vector<CellKind> make_registry() {
  std::vector<CellKind> kinds;
  kinds.push_back({"policy", "scripted policy on the environment, played on the cell's seed",
                   detail::option_specs<PolicyCellOptions>(), "", [] { return policy_names(); },
                   run_policy_cell, check_policy_cell,
                   [] { return detail::option_table<PolicyCellOptions>(); }});
  kinds.push_back({"reference",
                   "reference secrecy rates (the paper's baselines i and ii): optimal, non_uav",
                   {},
                   "",
                   [] {
                     return std::vector<std::string>{"optimal", "non_uav"};
                   },
                   run_reference_cell});
  const std::string offline_description =
      "offline solver of the SSMCMOP of (scenario, seed), clairvoyant or planned, its "
      "trajectories played on the realised episode";
#if SSMC_EXPERIMENTS_WITH_SOLVERS
  // The options are those the offline cell declares (OfflineCellOptions::describe); the names
  // of the kind are those of the solver registry.
  kinds.push_back({"offline", offline_description, detail::offline_option_specs(), "",
                   detail::offline_solver_names, detail::run_offline_cell,
                   detail::check_offline_cell, detail::offline_option_tables});
#else
  kinds.push_back({"offline", offline_description, {}, "built without ssmc::solvers", {}, {}});
#endif
  // The cell's own options (DrlCellOptions::describe) and the `agent` table, whose fields the
  // agent declares (drl/agent_config.hpp); `ssmc`, built without the agent, checks the first.
  const std::vector<OptionSpec> drl_options = detail::drl_cell_option_specs();
  const std::string drl_description =
      "deep-RL agent trained on the environment of the grid point (or loaded from a checkpoint), "
      "then played on the cell's seed";
#if SSMC_EXPERIMENTS_WITH_DRL
  kinds.push_back({"drl", drl_description, drl_options, "", detail::drl_algorithm_names,
                   detail::run_drl_cell, detail::check_drl_cell, detail::drl_agent_option_tables});
#elif defined(SSMC_EXPERIMENTS_DRL_PROGRAM)
  // The program of the same build that has the kind runs the studies and commands that need it
  // (experiments/app/launcher.hpp), so a cell of it never reaches this one.
  kinds.push_back({"drl",
                   drl_description,
                   drl_options,
                   "in the program " SSMC_EXPERIMENTS_DRL_PROGRAM ", which links LibTorch",
                   {},
                   {}});
#else
  kinds.push_back(
      {"drl", drl_description, drl_options, "built without ssmc::drl (LibTorch)", {}, {}});
#endif
  return kinds;
}

}  // namespace

namespace detail {

std::vector<OptionSpec> option_specs(const FieldList& fields) {
  std::vector<OptionSpec> specs;
  for (const FieldSpec& f : fields.fields()) {
    const OptionType type = std::visit(
        [](auto* target) {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, bool>) return OptionType::boolean;
          if constexpr (std::is_same_v<T, std::string>) return OptionType::text;
          if constexpr (std::is_same_v<T, std::size_t> || std::is_same_v<T, int>)
            return OptionType::count;
          return OptionType::real;
        },
        f.target);
    specs.push_back({f.key, type, f.doc});
  }
  for (const FieldSection& s : fields.sections())
    specs.push_back({s.key, OptionType::table, s.doc});
  return specs;
}

}  // namespace detail

void check_option_value(const OptionSpec& option, const nlohmann::json& value,
                        const std::string& where) {
  const char* rule = nullptr;
  switch (option.type) {
    case OptionType::count:
      if (!value.is_number_unsigned() &&
          !(value.is_number_integer() && value.get<std::int64_t>() >= 0))
        rule = "must be a non-negative integer";
      break;
    case OptionType::real:
      if (!value.is_number() || !std::isfinite(value.get<double>())) rule = "must be a number";
      break;
    case OptionType::boolean:
      if (!value.is_boolean()) rule = "must be true or false";
      break;
    case OptionType::text:
      if (!value.is_string()) rule = "must be a string";
      break;
    case OptionType::table:
      if (!value.is_object()) rule = "must be a table of key = value";
      break;
  }
  if (rule)
    throw std::invalid_argument(fmt::format("{}: option {} = {}: {} ({})", where, option.name,
                                            value.dump(), rule, option.doc));
}

const OptionSpec* CellKind::option(std::string_view key) const {
  for (const auto& o : options)
    if (o.name == key) return &o;
  return nullptr;
}

std::vector<std::string> CellKind::option_names() const {
  std::vector<std::string> names;
  for (const auto& o : options) names.push_back(o.name);
  return names;
}

namespace {

const char* type_name(OptionType type) {
  switch (type) {
    case OptionType::count:
      return "count";
    case OptionType::real:
      return "real";
    case OptionType::boolean:
      return "flag";
    case OptionType::text:
      return "text";
    case OptionType::table:
      return "table";
  }
  return "";
}

std::string kind_reference(const CellKind& kind) {
  std::string out = fmt::format("## `{}`\n\n{}.\n\n", kind.name, kind.description);
  if (!kind.unavailable.empty()) return out + fmt::format("Not built: {}.\n", kind.unavailable);
  if (kind.names) out += fmt::format("Names: {}.\n\n", fmt::join(kind.names(), ", "));
  if (kind.options.empty()) return out + "No options.\n";
  // A kind that declares its options prints the declaration (defaults, ranges, sections);
  // the plain list is for a kind without one.
  if (kind.option_tables) return out + kind.option_tables();
  out += "| option | type | meaning |\n|---|---|---|\n";
  for (const auto& o : kind.options)
    out += fmt::format("| `{}` | {} | {} |\n", o.name, type_name(o.type), o.doc);
  return out;
}

}  // namespace

std::string options_reference(std::string_view name) {
  std::string out;
  for (const auto& kind : cell_kinds())
    if (name.empty() || kind.name == name) out += (out.empty() ? "" : "\n") + kind_reference(kind);
  // The scenario's sections, which every cell's grid point and a study's [scenario] set.
  if (name.empty() || name == "scenario")
    out += (out.empty() ? "" : "\n") +
           std::string(
               "## `scenario`\n\nThe scenario file's sections (a study's [scenario] "
               "overrides and grid keys such as `jamming.alice_cancels`), with the "
               "default scenario's values.\n\n") +
           scenario_options_markdown(default_scenario());
  if (out.empty()) {
    std::vector<std::string> known{"scenario"};
    for (const auto& kind : cell_kinds()) known.push_back(kind.name);
    throw std::invalid_argument(
        fmt::format("ssmc options: '{}' is unknown; known are {}", name, fmt::join(known, ", ")));
  }
  return out;
}

const std::vector<CellKind>& cell_kinds() {
  static const std::vector<CellKind> kinds = make_registry();
  return kinds;
}

const CellKind& find_cell_kind(std::string_view name) {
  for (const auto& kind : cell_kinds())
    if (kind.name == name) return kind;
  std::vector<std::string> known;
  for (const auto& kind : cell_kinds()) known.push_back(kind.name);
  throw std::invalid_argument(
      fmt::format("cell kind '{}' is unknown; known kinds are {}", name, fmt::join(known, ", ")));
}

CellResult run_cell(const Cell& cell) {
  const CellKind& kind = find_cell_kind(cell.kind);
  if (!kind.run)
    throw std::invalid_argument(
        fmt::format("cell kind '{}' is not built: {}", kind.name, kind.unavailable));
  CellResult result = kind.run(cell);
  // The reference point of the report's hypervolume shares (0 bit/s/Hz, this f2): 10 % above the
  // energy per slot of hovering (Eq. 11 at V = 0), the cost of UAVs that do nothing useful. f2
  // sums the UAVs' energies, so with several UAVs the reference is that of all of them hovering;
  // one UAV's would lie below every multi-UAV point and give every run a hypervolume of 0.
  result.metrics["hv_reference_f2_energy_j"] =
      1.1 * static_cast<double>(cell.scenario.uavs.size()) *
      propulsion_power_w(cell.scenario.propulsion, 0.0) * cell.scenario.time.slot_s;
  return result;
}

}  // namespace ssmc::experiments
