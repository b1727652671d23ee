#include "ssmc/experiments/detail/drl_cell.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/agent_policy.hpp"
#include "ssmc/drl/factory.hpp"
#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/drl/threads.hpp"
#include "ssmc/drl/trainer.hpp"
#include "ssmc/drl/training_environment.hpp"
#include "ssmc/experiments/detail/cell_options.hpp"
#include "ssmc/experiments/detail/drl_cell_options.hpp"
#include "ssmc/experiments/detail/episode_metrics.hpp"
#include "ssmc/option_reader.hpp"
#include "ssmc/reference_rates.hpp"

namespace ssmc::experiments::detail {
namespace {

// A folder of the system's temporary directory for one cell's snapshots, removed with the object.
class ScratchFolder {
 public:
  explicit ScratchFolder(const Cell& cell)
      : path_(std::filesystem::temp_directory_path() /
              fmt::format("ssmc-cell-{}-{}-{}", cell.key, ::getpid(),
                          std::hash<std::thread::id>{}(std::this_thread::get_id()))) {
    std::filesystem::remove_all(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A cell option and the agent table's field of the same name both given: which one would win
// is not something a study should have to know, so it is refused.
void refuse_twice(const Cell& cell, const std::string& key) {
  const auto agent = cell.options.find("agent");
  if (agent != cell.options.end() && agent->is_object() && agent->contains(key))
    throw std::invalid_argument(
        fmt::format("{}: solver '{}': option {} and option agent.{} both given: give one",
                    cell.experiment, cell.solver, key, key));
}

// The agent of the cell: its algorithm (the cell's name) and seed, the ssmc environment's and
// the scenario's defaults, the cell's shortcuts, then the `agent` table through the agent's own
// declaration (AgentConfig::describe).
drl::AgentConfig agent_config(const Cell& cell, const DrlCellOptions& options) {
  drl::AgentConfig config;
  config.algorithm = cell.name;
  config.seed = static_cast<std::int64_t>(cell.seed);
  drl::apply_environment_defaults(config, "ssmc");
  drl::apply_scenario_defaults(config, cell.scenario);
  const std::string where = fmt::format("{}: solver '{}'", cell.experiment, cell.solver);
  const auto given = [&](const char* key) { return cell.options.contains(key); };
  if (given("learning_rate")) {
    for (const char* key : {"actor_learning_rate", "critic_learning_rate"}) {
      if (given(key))
        throw std::invalid_argument(
            fmt::format("{}: option learning_rate and option {} both given: give one", where, key));
      refuse_twice(cell, key);
    }
    config.actor_learning_rate = options.learning_rate;
    config.critic_learning_rate = options.learning_rate;
  }
  const auto shortcut = [&](const char* key, auto& field, auto value) {
    if (!given(key)) return;
    refuse_twice(cell, key);
    field = value;
  };
  shortcut("actor_learning_rate", config.actor_learning_rate, options.actor_learning_rate);
  shortcut("critic_learning_rate", config.critic_learning_rate, options.critic_learning_rate);
  shortcut("hidden_width", config.hidden_width, static_cast<std::int64_t>(options.hidden_width));
  shortcut("soft_update", config.soft_update, options.soft_update);
  shortcut("weight_conditioned", config.weight_conditioned, options.weight_conditioned);
  if (given("weight")) {
    refuse_twice(cell, "weights");
    config.weights = drl::two_objective_weights(options.weight);
  }
  if (const auto it = cell.options.find("agent"); it != cell.options.end()) {
    for (const char* key : {"algorithm", "seed"})
      if (it->is_object() && it->contains(key))
        throw std::invalid_argument(
            fmt::format("{}: option agent.{}: set by the cell (its name and seed), not by options",
                        where, key));
    if (it->is_object())
      for (const auto& [key, value] : it->items())
        if (const std::string renamed = drl::legacy_agent_key(key); !renamed.empty())
          throw std::invalid_argument(fmt::format(
              "{}: option agent.{}: renamed agent.{} (options by algorithm)", where, key, renamed));
    FieldList fields;
    config.describe(fields);
    read_fields(*it, fields, "agent", where + ": option");
  }
  return config;
}

// The cell's own options (DrlCellOptions::describe), read with the agent table left to
// agent_config.
DrlCellOptions cell_options(const Cell& cell) {
  Cell without_agent = cell;
  without_agent.options.erase("agent");
  return read_cell_options<DrlCellOptions>(without_agent);
}

// LibTorch's initialisers draw from its one global generator, which each agent seeds in its
// constructor: constructions take turns so that concurrent cells initialise reproducibly.
std::unique_ptr<drl::Agent> make_agent_reproducibly(const drl::AgentConfig& config,
                                                    const drl::TrainingEnvironment& env) {
  static std::mutex construction;
  std::lock_guard lock(construction);
  return drl::make_agent(config, env.observation_size(), env.action_size(), env.reward_size());
}

}  // namespace

std::string drl_agent_option_tables() {
  drl::AgentConfig config;
  drl::apply_environment_defaults(config, "ssmc");
  drl::apply_scenario_defaults(config, default_scenario());
  FieldList fields;
  config.describe(fields);
  return option_table<DrlCellOptions>() +
         "\nThe `agent` table (type table): every field of the agent, with the defaults of a drl "
         "cell on the "
         "default scenario (the cell sets `algorithm` and `seed`), then each algorithm's "
         "section:\n\n" +
         fields_markdown(fields, "agent");
}

std::vector<std::string> drl_algorithm_names() {
  return drl::algorithm_names();
}

void check_drl_cell(const Cell& cell) {
  const DrlCellOptions options = cell_options(cell);
  if (!options.checkpoint.empty()) checkpoint_state(cell, options.checkpoint);
  const drl::AgentConfig config = agent_config(cell, options);
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        fmt::format("{}: solver '{}': {}", cell.experiment, cell.solver, e.what()));
  }
}

namespace {

// The agent a drl cell plays, trained in the cell or loaded from a checkpoint, and what is known of
// its training.
struct PreparedAgent {
  drl::AgentConfig config;
  std::unique_ptr<drl::Agent> agent;
  CellResult partial;  // training curves, evaluations and metrics; the played part comes later
};

}  // namespace

// A folder written by `ssmc train`: its trainer.json says the algorithm and the configuration,
// which must be the cell's algorithm and an agent of the ssmc environment.
nlohmann::json checkpoint_state(const Cell& cell, const std::filesystem::path& folder) {
  const std::string where = fmt::format("{}: solver '{}': option checkpoint = {}", cell.experiment,
                                        cell.solver, folder.string());
  if (!std::filesystem::is_regular_file(folder / "trainer.json"))
    throw std::invalid_argument(where + ": not a folder of ssmc train (no trainer.json)");
  nlohmann::json state;
  try {
    state = drl::read_trainer_json(folder / "trainer.json");
  } catch (const std::exception& e) {
    throw std::invalid_argument(fmt::format("{}: {}", where, e.what()));
  }
  const std::string environment = state.value("env", std::string("ssmc"));
  if (environment != "ssmc")
    throw std::invalid_argument(
        fmt::format("{}: trained on '{}'; the drl kind plays agents of the ssmc environment", where,
                    environment));
  const nlohmann::json* config = state.contains("config") ? &state.at("config") : nullptr;
  const std::string algorithm = config && config->is_object() && config->contains("algorithm") &&
                                        config->at("algorithm").is_string()
                                    ? config->at("algorithm").get<std::string>()
                                    : std::string();
  if (algorithm != cell.name)
    throw std::invalid_argument(
        fmt::format("{}: holds a '{}' agent, not '{}'", where, algorithm, cell.name));
  return state;
}

namespace {

PreparedAgent train_agent(const Cell& cell, const DrlCellOptions& options) {
  PreparedAgent prepared{agent_config(cell, options), nullptr, {}};
  const drl::AgentConfig& config = prepared.config;
  auto env = drl::make_ssmc_training_environment(cell.scenario, config);
  if (env->reward_size() != 2)
    throw std::invalid_argument(
        fmt::format("{}: solver '{}': the drl cell kind needs the two "
                    "objectives of the ssmc environment, not {}",
                    cell.experiment, cell.solver, env->reward_size()));
  prepared.agent = make_agent_reproducibly(config, *env);
  const std::vector<double> reporting = config.resolved_weights(env->reward_size());

  Curve training{"training_return", "episode", {}, {}};
  drl::TrainerOptions trainer;
  trainer.total_steps = options.episodes * env->max_episode_steps();
  trainer.seed = cell.seed;
  trainer.eval_every_episodes = options.evaluation_every;
  trainer.eval_episodes = options.evaluation_episodes;
  trainer.progress = false;
  trainer.handle_signals = false;
  if (config.weight_conditioned) trainer.eval_weights = {reporting};
  trainer.validation_episodes = options.validation_episodes;
  if (!config.weight_conditioned)
    trainer.selection_weights = config.judging_weights(env->reward_size());
  // The trainer keeps its best snapshot in DIR/best; a sweep cell has no folder of its own, so
  // the snapshot lives in a scratch folder for the cell's lifetime (checkpoints only at the end).
  const ScratchFolder scratch(cell);
  if (options.validation_episodes > 0) {
    trainer.out_dir = scratch.path();
    trainer.checkpoint_every_steps = std::numeric_limits<std::uint64_t>::max();
  }
  trainer.on_episode = [&](std::uint64_t episode, std::uint64_t, const drl::EpisodeSummary& s) {
    training.x.push_back(static_cast<double>(episode));
    training.y.push_back(drl::scalarise(s.reward_sum, reporting));
  };
  const auto started = std::chrono::steady_clock::now();
  const drl::TrainingResult trained = drl::train(*prepared.agent, *env, trainer);
  const double train_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const bool selected =
      options.validation_episodes > 0 && !std::isnan(trained.best_validation_score);
  if (selected) prepared.agent->load(scratch.path() / "best");

  CellResult& result = prepared.partial;
  Curve evaluation{"evaluation_return", "episode", {}, {}};
  for (const auto& e : trained.evaluations) {
    result.evaluations.push_back({static_cast<std::int64_t>(e.at_episodes),
                                  static_cast<std::int64_t>(e.at_env_steps), e.metric_means.at(0),
                                  e.metric_means.at(1)});
    evaluation.x.push_back(static_cast<double>(e.at_episodes));
    evaluation.y.push_back(drl::scalarise(e.mean_reward_sum, reporting));
  }
  result.curves.push_back(std::move(training));
  result.curves.push_back(std::move(evaluation));
  result.metrics["train_episodes"] = static_cast<double>(trained.episodes);
  result.metrics["train_steps"] = static_cast<double>(trained.env_steps);
  result.metrics["train_s"] = train_s;
  // Which agent was judged: the best-validated snapshot (its step and score) or the final one.
  result.metrics["selected_at_env_steps"] =
      static_cast<double>(selected ? trained.best_at_env_steps : trained.env_steps);
  if (selected) result.metrics["validation_score"] = trained.best_validation_score;
  result.metrics["validation_episodes"] = static_cast<double>(options.validation_episodes);
  return prepared;
}

PreparedAgent load_agent(const Cell& cell, const std::filesystem::path& folder) {
  const nlohmann::json state = checkpoint_state(cell, folder);
  PreparedAgent prepared{{}, nullptr, {}};
  try {
    prepared.config = drl::config_from_json(state.at("config"));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: solver '{}': option checkpoint = {}: {}",
                                            cell.experiment, cell.solver, folder.string(),
                                            e.what()));
  }
  auto env = drl::make_ssmc_training_environment(cell.scenario, prepared.config);
  prepared.agent = make_agent_reproducibly(prepared.config, *env);
  prepared.agent->load(folder);
  const double steps = static_cast<double>(state.value("env_steps", std::uint64_t{0}));
  prepared.partial.metrics["train_episodes"] =
      static_cast<double>(state.value("episodes", std::uint64_t{0}));
  prepared.partial.metrics["train_steps"] = steps;
  prepared.partial.metrics["selected_at_env_steps"] = steps;
  if (state.contains("validation_score") && state.at("validation_score").is_number())
    prepared.partial.metrics["validation_score"] = state.at("validation_score").get<double>();
  return prepared;
}

// The agent's deterministic episodes on the cell's played seeds, under its current weights.
std::vector<EpisodeResult> play_agent(const Cell& cell, const DrlCellOptions& options,
                                      drl::AgentPolicy& policy, TimedPolicy* timed) {
  env::SsmcEnv played(cell.scenario);
  std::vector<EpisodeResult> episodes;
  for (const std::uint64_t seed : played_seeds(cell, options.evaluation_seeds))
    episodes.push_back(timed ? run_episode(played, *timed, seed)
                             : run_episode(played, policy, seed));
  return episodes;
}

}  // namespace

CellResult run_drl_cell(const Cell& cell) {
  drl::pin_threads();
  const DrlCellOptions options = cell_options(cell);
  PreparedAgent prepared = options.checkpoint.empty() ? train_agent(cell, options)
                                                      : load_agent(cell, options.checkpoint);
  const drl::AgentConfig& config = prepared.config;
  drl::Agent& agent = *prepared.agent;
  const std::vector<double> reporting = config.resolved_weights(2);

  drl::AgentPolicy policy(agent, config.keep_in_region);
  if (config.weight_conditioned) agent.set_weights(reporting);
  TimedPolicy timed(policy);
  const std::vector<EpisodeResult> episodes = play_agent(cell, options, policy, &timed);
  CellResult result = played_result(episodes, cell);
  add_latency(result, timed.seconds());
  for (auto& curve : prepared.partial.curves) result.curves.push_back(std::move(curve));
  result.evaluations = std::move(prepared.partial.evaluations);
  for (const auto& [name, value] : prepared.partial.metrics) result.metrics[name] = value;
  const std::vector<double> mean_return{result.metrics.at("reward_secrecy_sum"),
                                        result.metrics.at("reward_energy_sum")};
  result.metrics["scalarised_return"] = drl::scalarise(mean_return, reporting);
  result.metrics["weight_tau_1"] = reporting.front();
  result.front->points.front().weight = reporting.front();

  if (config.weight_conditioned) {
    // One policy for every weight: the front of the played realisation(s).
    for (int k = 0; k <= 10; ++k) {
      const double tau_1 = k / 10.0;
      if (std::abs(tau_1 - reporting.front()) < 1e-12) continue;
      agent.set_weights(drl::two_objective_weights(tau_1));
      const std::vector<EpisodeResult> e = play_agent(cell, options, policy, nullptr);
      pareto::FrontPoint point = played_result(e, cell).front->points.front();
      point.weight = tau_1;
      result.front->points.push_back(std::move(point));
    }
    agent.set_weights(reporting);
  }
  return result;
}

}  // namespace ssmc::experiments::detail
