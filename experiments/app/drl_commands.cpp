// `ssmc train` and `ssmc bench inference` on ssmc::drl (commands.hpp):
//   ssmc train --algo transsac|sac|td3|ddpg|ppo [--env ssmc|pendulum] [--scenario F] --steps N
//              --seed S --out DIR [--resume] [--weight tau1 | --weight-conditioned] [--set k=v]...
//              [--force]
//   ssmc bench inference --checkpoint DIR [--decisions N]        (decision latency, one thread)
// (`ssmc evaluate` of a checkpoint is a cell of the experiments' registry.)
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/checkpoint.hpp"
#include "ssmc/drl/factory.hpp"
#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/drl/threads.hpp"
#include "ssmc/drl/trainer.hpp"
#include "ssmc/experiments/evaluate.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::cli {

using namespace ssmc::drl;
namespace fs = std::filesystem;

namespace {

struct TrainArguments {
  std::string algorithm, environment = "ssmc", scenario, out;
  std::uint64_t steps = 50000, seed = 1, checkpoint_every = 10000;
  std::size_t eval_every = 10, eval_episodes = 10, validation_episodes = 20;
  bool resume = false, weight_conditioned = false, no_progress = false, force = false;
  std::vector<double> weight;  // tau_1, at most one
  std::vector<std::string> overrides;
};

std::vector<std::vector<double>> tau_sweep() {
  std::vector<std::vector<double>> sweep;
  for (int k = 0; k <= 10; ++k) sweep.push_back(two_objective_weights(k / 10.0));
  return sweep;
}

// A folder a training wrote: the trainer publishes DIR/checkpoint and DIR/best whole, each with
// its trainer.json (DIR/checkpoint.old keeps the previous checkpoint for a moment where the file
// system cannot exchange two folders atomically).
bool is_training_folder(const fs::path& dir) {
  for (const char* sub : {"checkpoint", "checkpoint.old", "best"})
    if (fs::is_regular_file(dir / sub / "trainer.json")) return true;
  return false;
}

// A fresh run replaces DIR/checkpoint, DIR/best and the CSV logs: into a folder of another
// training that is what the docs promise, into any other non-empty folder it would delete the
// user's files, so it is refused before anything is written unless --force says so. --resume
// into a folder without a checkpoint starts over, so it is checked the same way.
void check_out_folder(const TrainArguments& a) {
  const fs::path out(a.out);
  std::error_code ec;
  const auto status = fs::status(out, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw std::invalid_argument(
        fmt::format("--out {}: exists and is not a folder; a folder is expected", a.out));
  if (a.force || fs::is_empty(out) || is_training_folder(out)) return;
  throw std::invalid_argument(fmt::format(
      "--out {}: the folder is not empty and holds no training (no checkpoint/trainer.json or "
      "best/trainer.json); training would replace its checkpoint/, best/ and CSV files: choose a "
      "new or empty folder, or pass --force to train into it anyway",
      a.out));
}

// The agent fields the command line sets with options of its own: --set may not say otherwise,
// as one of the two would be dropped silently (`--algo sac --set algorithm=ppo` trained PPO).
void check_overrides_agree(const TrainArguments& a, const AgentConfig& before,
                           const AgentConfig& after) {
  auto refuse = [&](const char* key, const std::string& set, const std::string& option) {
    throw std::invalid_argument(fmt::format("--set {}={} conflicts with {}: give it once, with {}",
                                            key, set, option, option.substr(0, option.find(' '))));
  };
  if (after.algorithm != before.algorithm)
    refuse("algorithm", after.algorithm, "--algo " + a.algorithm);
  if (after.seed != before.seed)
    refuse("seed", std::to_string(after.seed), "--seed " + std::to_string(a.seed));
  if (!a.weight.empty() && after.weights != before.weights)
    refuse("weights", fmt::format("{}", fmt::join(after.weights, ",")),
           fmt::format("--weight {}", a.weight.front()));
  if (after.weight_conditioned != before.weight_conditioned)
    refuse("weight_conditioned", after.weight_conditioned ? "true" : "false",
           a.weight_conditioned ? "--weight-conditioned" : "--weight-conditioned (not given)");
}

void run_train(const TrainArguments& a) {
  check_out_folder(a);
  if (a.environment != "ssmc" && !a.scenario.empty())
    throw std::invalid_argument(
        fmt::format("--scenario {} with --env {}: only the ssmc environment reads a scenario",
                    a.scenario, a.environment));
  pin_threads();
  AgentConfig config;
  config.algorithm = a.algorithm;
  config.seed = static_cast<std::int64_t>(a.seed);
  config.weight_conditioned = a.weight_conditioned;
  apply_environment_defaults(config, a.environment);
  // Read once: the agent's defaults and the environment come from the same scenario.
  std::optional<Scenario> scenario;
  std::string scenario_hash_trained_on;
  if (a.environment == "ssmc") {
    scenario = load_scenario_or_default(a.scenario);
    scenario_hash_trained_on = scenario_hash(*scenario);
    apply_scenario_defaults(config, *scenario);
  }
  // A run resumed on another scenario (a relative --scenario from another folder, or an edited
  // file) would go on training on it silently: the checkpoint records the hash it started on.
  if (const fs::path state = fs::path(a.out) / "checkpoint" / "trainer.json";
      a.resume && scenario && fs::is_regular_file(state))
    experiments::check_trained_scenario(read_trainer_json(state), *scenario,
                                        "--resume: " + state.parent_path().string(), a.scenario);
  const AgentConfig before_overrides = config;
  for (const auto& o : a.overrides) apply_override(config, o);
  check_overrides_agree(a, before_overrides, config);
  auto env = scenario ? make_ssmc_training_environment(std::move(*scenario), config)
                      : make_training_environment(a.environment, a.scenario, config);
  if (!a.weight.empty()) {
    if (env->reward_size() != 2)
      throw std::invalid_argument("--weight needs an environment with two objectives (--env ssmc)");
    config.weights = two_objective_weights(a.weight.front());
  }
  config.weight_conditioned = a.weight_conditioned;
  if (a.weight_conditioned && env->reward_size() < 2)
    throw std::invalid_argument("--weight-conditioned needs several objectives (--env ssmc)");
  auto agent = make_agent(config, env->observation_size(), env->action_size(), env->reward_size());

  TrainerOptions options;
  options.total_steps = a.steps;
  options.seed = a.seed;
  options.eval_every_episodes = a.eval_every;
  options.eval_episodes = a.eval_episodes;
  options.validation_episodes = a.validation_episodes;
  if (!a.weight_conditioned) options.selection_weights = config.judging_weights(env->reward_size());
  options.checkpoint_every_steps = a.checkpoint_every;
  options.out_dir = a.out;
  options.resume = a.resume;
  options.progress = !a.no_progress;
  // Absolute, so that `ssmc evaluate --checkpoint` from any folder reads the same file; its hash
  // lets evaluate refuse a file that changed since.
  if (!a.scenario.empty()) options.scenario_path = fs::canonical(a.scenario).string();
  if (a.weight_conditioned) options.eval_weights = tau_sweep();
  options.run_info = {{"config", config_to_json(config)},
                      {"observation_size", env->observation_size()},
                      {"action_size", env->action_size()},
                      {"reward_size", env->reward_size()}};
  if (scenario_hash_trained_on.size()) options.run_info["scenario_hash"] = scenario_hash_trained_on;
  const TrainingResult r = train(*agent, *env, options);
  std::cout << fmt::format(
      "{} {} steps, {} episodes{}; checkpoint {}/checkpoint, evaluations {}/evaluations.csv\n",
      r.interrupted ? "interrupted after" : "trained", r.env_steps, r.episodes,
      r.interrupted ? " (checkpoint saved, resume with --resume)" : "", a.out, a.out);
  if (!r.evaluations.empty()) {
    const Evaluation& e = r.evaluations.back();
    std::cout << fmt::format("last evaluation: mean scalarised return {:.6g}",
                             e.mean_scalarised_return);
    const auto names = env->metric_names();
    for (std::size_t k = 0; k < names.size(); ++k)
      std::cout << fmt::format(", {} {:.6g}", names[k], e.metric_means[k]);
    std::cout << "\n";
  }
  if (!std::isnan(r.best_validation_score))
    std::cout << fmt::format(
        "best validation score {:.6g} ({} validation episodes) at {} steps: {}/best\n",
        r.best_validation_score, a.validation_episodes, r.best_at_env_steps, a.out);
  if (r.interrupted) throw CLI::RuntimeError(130);
}

struct Loaded {
  std::unique_ptr<TrainingEnvironment> env;
  std::unique_ptr<Agent> agent;
  AgentConfig config;
  nlohmann::json state;
};

Loaded load_trained(const fs::path& checkpoint) {
  Loaded l;
  l.state = read_trainer_json(checkpoint / "trainer.json");
  l.config = config_from_json(l.state.at("config"));
  const std::string env = l.state.at("env").get<std::string>();
  if (env == "ssmc") {
    const std::string file = l.state.value("scenario", std::string());
    Scenario scenario = load_scenario_or_default(file);
    experiments::check_trained_scenario(l.state, scenario, "--checkpoint " + checkpoint.string(),
                                        file);
    l.env = make_ssmc_training_environment(std::move(scenario), l.config);
  } else {
    l.env = make_training_environment(env, l.state.value("scenario", std::string()), l.config);
  }
  l.agent =
      make_agent(l.config, l.env->observation_size(), l.env->action_size(), l.env->reward_size());
  l.agent->load(checkpoint);
  return l;
}

// The latencies are kept to sort them: 10^8 decisions (800 MB, hours of timing) is more than any
// quantile needs.
constexpr std::size_t kMaxDecisions = 100000000;

void run_bench_inference(const std::string& checkpoint, std::size_t decisions) {
  // No decision has no median (the quantiles read an empty vector).
  if (decisions < 1 || decisions > kMaxDecisions)
    throw std::invalid_argument(fmt::format(
        "bench inference: --decisions {}: must be >= 1 and <= {}", decisions, kMaxDecisions));
  pin_threads();
  Loaded l = load_trained(checkpoint);
  std::vector<double> latencies_us;
  latencies_us.reserve(decisions);
  std::uint64_t episode = 0;
  while (latencies_us.size() < decisions) {
    const std::uint64_t seed = derive_seed(20250101, "bench-inference", episode++);
    l.agent->begin_episode(seed, false);
    std::vector<double> obs = l.env->reset(seed);
    for (bool done = false; !done && latencies_us.size() < decisions;) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<double> action = l.agent->act(obs, false);
      const auto t1 = std::chrono::steady_clock::now();
      latencies_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      TrainingStep s = l.env->step(action);
      done = s.result.done();
      obs = std::move(s.result.observation);
    }
  }
  std::sort(latencies_us.begin(), latencies_us.end());
  auto quantile = [&](double q) {
    return latencies_us[std::min(latencies_us.size() - 1,
                                 std::size_t(q * double(latencies_us.size())))];
  };
  std::cout << fmt::format(
      "{} decision latency over {} decisions (1 thread, BLAS {}): median {:.1f} us, p99 {:.1f} us, "
      "max {:.1f} us\n",
      l.agent->algorithm(), decisions, blas_config().empty() ? "reference" : blas_config(),
      quantile(0.5), quantile(0.99), latencies_us.back());
}

}  // namespace

void add_drl_commands(CLI::App& app) {
  auto args = std::make_shared<TrainArguments>();
  CLI::App* train_cmd = app.add_subcommand("train", "train a deep-RL agent");
  train_cmd->add_option("--algo", args->algorithm, "transsac, sac, td3, ddpg or ppo")->required();
  train_cmd->add_option("--env", args->environment, "ssmc (default) or pendulum");
  train_cmd->add_option("--scenario", args->scenario,
                        "scenario TOML (default scenario when absent)");
  train_cmd->add_option("--steps", args->steps, "environment steps in total (default 50000)");
  train_cmd->add_option("--seed", args->seed, "seed of the run (default 1)");
  train_cmd->add_option("--out", args->out, "output folder")->required();
  train_cmd->add_flag("--resume", args->resume, "continue from DIR/checkpoint");
  auto* weight =
      train_cmd->add_option("--weight", args->weight, "tau_1 of the scalarisation")->expected(1);
  auto* conditioned = train_cmd->add_flag("--weight-conditioned", args->weight_conditioned,
                                          "tau as network input: one run for every weight");
  weight->excludes(conditioned);
  train_cmd->add_option("--eval-every", args->eval_every,
                        "episodes between evaluations (default 10)");
  train_cmd->add_option("--eval-episodes", args->eval_episodes,
                        "episodes per evaluation (default 10)");
  train_cmd->add_option("--validation-episodes", args->validation_episodes,
                        "episodes on held-out validation seeds per evaluation; the best snapshot "
                        "goes to DIR/best (default 20, 0: off)");
  train_cmd->add_option("--checkpoint-every", args->checkpoint_every,
                        "steps between checkpoints (default 10000)");
  train_cmd->add_option("--set", args->overrides,
                        "agent parameter key=value (repeatable), an algorithm's own in its "
                        "section: --set td3.policy_delay=3; every key, default and range: ssmc "
                        "options drl");
  train_cmd->add_flag("--no-progress", args->no_progress, "no progress bar");
  train_cmd->add_flag("--force", args->force,
                      "train into a non-empty folder that holds no training (its checkpoint/, "
                      "best/ and CSV logs are replaced)");
  train_cmd->callback([args] { run_train(*args); });

  // Other areas may add their own `bench` subcommands: share the parent.
  CLI::App* bench_cmd = nullptr;  // CLI11 2.1 has no get_subcommand_no_throw
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "bench") bench_cmd = sub;
  if (bench_cmd == nullptr) {
    bench_cmd = app.add_subcommand("bench", "timings");
    bench_cmd->require_subcommand(1);
  }
  auto inference = std::make_shared<std::pair<std::string, std::size_t>>("", 10000);
  CLI::App* inf =
      bench_cmd->add_subcommand("inference", "decision latency of a trained agent, one thread");
  inf->add_option("--checkpoint", inference->first, "DIR/checkpoint of ssmc train")->required();
  inf->add_option("--decisions", inference->second, "decisions timed (default 10000)");
  inf->callback([inference] { run_bench_inference(inference->first, inference->second); });
}

}  // namespace ssmc::cli
