#include "ssmc/experiments/evaluate.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ssmc/evaluation_seeds.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/scenario.hpp"

#if SSMC_EXPERIMENTS_WITH_DRL
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/factory.hpp"
#include "ssmc/drl/threads.hpp"
#include "ssmc/drl/trainer.hpp"
#include "ssmc/drl/training_environment.hpp"
#endif

namespace ssmc::experiments {
namespace {

namespace fs = std::filesystem;

Evaluated evaluate_cell(const Cell& cell, const std::string& method) {
  CellResult result = run_cell(cell);
  Evaluated out;
  out.method = method;
  out.front = std::move(*result.front);
  out.metrics = std::move(result.metrics);
  out.trajectories_csv = std::move(result.episode_trajectories_csv);
  if (out.trajectories_csv.empty()) out.trajectories_csv.push_back(result.trajectory_csv);
  return out;
}

nlohmann::json read_state(const fs::path& folder) {
  const fs::path file = folder / "trainer.json";
  if (!fs::is_regular_file(file))
    throw std::invalid_argument(
        fmt::format("evaluate: --checkpoint {}: not a folder of ssmc train (no trainer.json)",
                    folder.string()));
  std::ifstream in(file);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(
        fmt::format("evaluate: {}: not valid JSON (a damaged checkpoint?)", file.string()));
  }
}

#if SSMC_EXPERIMENTS_WITH_DRL
// The mean return of a Pendulum-v1 agent on the fixed evaluation seeds.
Evaluated evaluate_check_environment(const fs::path& folder, const nlohmann::json& state,
                                     std::size_t episodes) {
  drl::pin_threads();
  const drl::AgentConfig config = drl::config_from_json(state.at("config"));
  const std::string environment = state.at("env").get<std::string>();
  auto env =
      drl::make_training_environment(environment, state.value("scenario", std::string()), config);
  auto agent =
      drl::make_agent(config, env->observation_size(), env->action_size(), env->reward_size());
  agent->load(folder);
  const auto seeds = evaluation_seeds(episodes, state.value("eval_seed_base", kEvaluationSeedBase));
  const drl::Evaluation e = drl::evaluate_agent(*agent, *env, seeds);
  Evaluated out;
  out.method = agent->algorithm();
  out.environment = environment;
  out.front = pareto::Front{{"mean_return"}, {pareto::Direction::maximise}, {}};
  pareto::FrontPoint p;
  p.solver = out.method;
  p.scenario = environment;
  p.seed = state.value("seed", std::uint64_t{0});
  p.objectives = {e.mean_reward_sum.at(0)};
  p.extras = {{"episodes", std::to_string(episodes)},
              {"env_steps", std::to_string(state.value("env_steps", std::uint64_t{0}))}};
  out.front.points.push_back(std::move(p));
  return out;
}
#endif

}  // namespace

void check_trained_scenario(const nlohmann::json& state, const Scenario& scenario,
                            const std::string& where, const std::string& file) {
  if (!state.is_object() || !state.contains("scenario_hash") ||
      !state.at("scenario_hash").is_string())
    return;
  const std::string trained = state.at("scenario_hash").get<std::string>();
  const std::string now = scenario_hash(scenario);
  if (trained == now) return;
  throw std::invalid_argument(fmt::format(
      "{}: {} has scenario hash {}, but the agent was trained on scenario hash {}: restore the "
      "scenario file it was trained on",
      where, file.empty() ? std::string("the default scenario") : "scenario " + file, now,
      trained));
}

Evaluated evaluate_method(const EvaluateRequest& request) {
  if (request.checkpoint.empty() == request.policy.empty())
    throw std::invalid_argument("evaluate: give either --checkpoint DIR or --policy NAME");
  if (request.episodes == 0)
    throw std::invalid_argument(
        "evaluate: --episodes 0: must be >= 1 (a front row needs played episodes)");
  if (!request.policy.empty()) {
    const Cell cell =
        make_cell("evaluate", load_scenario_or_default(request.scenario), "policy", request.policy,
                  {{"evaluation_seeds", request.episodes}}, kEvaluationSeedBase);
    return evaluate_cell(cell, request.policy);
  }
  if (!request.scenario.empty())
    throw std::invalid_argument(fmt::format(
        "evaluate: --scenario {}: an agent is judged on the scenario it was trained on (its "
        "trainer.json); --scenario goes with --policy",
        request.scenario));
  const fs::path folder(request.checkpoint);
  const nlohmann::json state = read_state(folder);
  const std::string environment = state.value("env", std::string("ssmc"));
  const std::string algorithm =
      state.contains("config") ? state.at("config").value("algorithm", std::string()) : "";
  if (environment != "ssmc") {
#if SSMC_EXPERIMENTS_WITH_DRL
    return evaluate_check_environment(folder, state, request.episodes);
#endif
  }
  const std::string file = state.value("scenario", std::string());
  Scenario scenario = load_scenario_or_default(file);
  check_trained_scenario(state, scenario, "--checkpoint " + request.checkpoint, file);
  const Cell cell =
      make_cell("evaluate", std::move(scenario), "drl", algorithm,
                {{"checkpoint", folder.string()}, {"evaluation_seeds", request.episodes}},
                state.value("eval_seed_base", kEvaluationSeedBase));
  return evaluate_cell(cell, algorithm);
}

}  // namespace ssmc::experiments
