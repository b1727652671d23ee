#include "ssmc/experiments/cell_kinds.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ssmc/experiments/detail/cell_options.hpp"
#include "ssmc/experiments/detail/episode_metrics.hpp"
#include "ssmc/policies.hpp"
#include "ssmc/reference_rates.hpp"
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

template <class T>
T option(const Cell& cell, const std::string& key, T fallback) {
  detail::read_option(cell, key, fallback);
  return fallback;
}

CellResult run_policy_cell(const Cell& cell) {
  PolicyOptions po;
  po.violation_probability = option(cell, "violation_probability", po.violation_probability);
  po.grid_points_xy = option(cell, "grid_points_xy", po.grid_points_xy);
  po.grid_points_z = option(cell, "grid_points_z", po.grid_points_z);
  po.power_levels = option(cell, "power_levels", po.power_levels);
  env::SsmcEnv env(cell.scenario);
  const std::unique_ptr<Policy> inner = make_policy(cell.name, po);
  detail::TimedPolicy policy(*inner);
  std::vector<EpisodeResult> episodes;
  for (const std::uint64_t seed : detail::played_seeds(cell))
    episodes.push_back(run_episode(env, policy, seed));
  CellResult result = detail::played_result(episodes, cell);
  detail::add_latency(result, policy.seconds());
  return result;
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
  using T = OptionType;
  // The kinds that end in played episodes: one on the cell's seed, or several (ssmc evaluate).
  const OptionSpec evaluation_seeds_option{
      "evaluation_seeds", T::count,
      "0: one episode on the cell's seed; n: the row pools n episodes on the seeds "
      "derive_seed(seed, \"evaluation\", k)"};
  kinds.push_back({"policy",
                   "scripted policy on the environment, played on the cell's seed",
                   {{"violation_probability", T::real, "chance level of the C6/C7 bound"},
                    {"grid_points_xy", T::count, "greedy search grid per horizontal axis"},
                    {"grid_points_z", T::count, "greedy search grid in altitude"},
                    {"power_levels", T::count, "greedy candidate powers"},
                    evaluation_seeds_option},
                   "",
                   [] { return policy_names(); },
                   run_policy_cell});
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
                   detail::check_offline_cell, "", detail::offline_option_tables});
#else
  kinds.push_back({"offline", offline_description, {}, "built without ssmc::solvers", {}, {}});
#endif
  // AgentConfig fields that sweeps vary (solvers/drl/include/ssmc/drl/agent_config.hpp); any
  // other field through the `agent` table of key = value overrides.
  const std::vector<OptionSpec> drl_options{
      {"episodes", T::count, "training episodes"},
      {"evaluation_every", T::count, "episodes between evaluations"},
      {"evaluation_episodes", T::count, "episodes of each evaluation"},
      {"validation_episodes", T::count, "held-out episodes that choose the best snapshot"},
      {"learning_rate", T::real, "actor and critic learning rate"},
      {"actor_learning_rate", T::real, "actor learning rate"},
      {"critic_learning_rate", T::real, "critic learning rate"},
      {"hidden_width", T::count, "neurons per hidden layer"},
      {"soft_update", T::real, "soft update rate of the target networks"},
      {"weight", T::real, "tau_1 of Eq. 19"},
      {"weight_conditioned", T::boolean, "one policy for every weight"},
      {"agent", T::table, "any other AgentConfig key = value"},
      {"checkpoint", T::text,
       "a folder of ssmc train (DIR/best or DIR/checkpoint): the agent is loaded, not trained"},
      evaluation_seeds_option};
  const std::string drl_description =
      "deep-RL agent trained on the environment of the grid point (or loaded from a checkpoint), "
      "then played on the cell's seed";
#if SSMC_EXPERIMENTS_WITH_DRL
  kinds.push_back({"drl", drl_description, drl_options, "", detail::drl_algorithm_names,
                   detail::run_drl_cell, detail::check_drl_cell, "",
                   detail::drl_agent_option_tables});
#elif defined(SSMC_EXPERIMENTS_DRL_PROGRAM)
  kinds.push_back({"drl",
                   drl_description,
                   drl_options,
                   "in the program " SSMC_EXPERIMENTS_DRL_PROGRAM ", which links LibTorch",
                   {},
                   {},
                   {},
                   SSMC_EXPERIMENTS_DRL_PROGRAM});
#else
  kinds.push_back(
      {"drl", drl_description, drl_options, "built without ssmc::drl (LibTorch)", {}, {}});
#endif
  return kinds;
}

}  // namespace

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
  if (!kind.program.empty()) throw KindInOtherProgram(kind.name, kind.program);
  std::string out = fmt::format("## `{}`\n\n{}.\n\n", kind.name, kind.description);
  if (!kind.unavailable.empty()) return out + fmt::format("Not built: {}.\n", kind.unavailable);
  if (kind.names) out += fmt::format("Names: {}.\n\n", fmt::join(kind.names(), ", "));
  if (kind.options.empty()) return out + "No options.\n";
  out += "| option | type | meaning |\n|---|---|---|\n";
  for (const auto& o : kind.options)
    out += fmt::format("| `{}` | {} | {} |\n", o.name, type_name(o.type), o.doc);
  if (kind.option_tables) out += "\n" + kind.option_tables();
  return out;
}

}  // namespace

std::string options_reference(std::string_view name) {
  std::string out;
  for (const auto& kind : cell_kinds())
    if (name.empty() || kind.name == name) out += (out.empty() ? "" : "\n") + kind_reference(kind);
  if (out.empty()) find_cell_kind(name);  // throws, listing the kinds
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
  if (!kind.program.empty()) throw KindInOtherProgram(kind.name, kind.program);
  if (!kind.run)
    throw std::invalid_argument(
        fmt::format("cell kind '{}' is not built: {}", kind.name, kind.unavailable));
  CellResult result = kind.run(cell);
  // The reference point of the report's hypervolume shares (0 bit/s/Hz, this f2): 10 % above the
  // energy per slot of hovering (Eq. 11 at V = 0), the cost of a UAV that does nothing useful.
  result.metrics["hv_reference_f2_energy_j"] =
      1.1 * propulsion_power_w(cell.scenario.propulsion, 0.0) * cell.scenario.time.slot_s;
  return result;
}

}  // namespace ssmc::experiments
