#include "ssmc/drl/trainer.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <csignal>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "ssmc/atomic_file.hpp"
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/detail/progress_bar.hpp"
#include "ssmc/drl/scalarisation.hpp"
#include "ssmc/random.hpp"

namespace ssmc::drl {

namespace fs = std::filesystem;

std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {

extern "C" void handle_stop_signal(int) {
  stop_requested().store(true);
}

// Installs the handler for the duration of train() and restores the previous one.
class StopSignalScope {
 public:
  StopSignalScope() {
    stop_requested().store(false);
    previous_int_ = std::signal(SIGINT, handle_stop_signal);
    previous_term_ = std::signal(SIGTERM, handle_stop_signal);
  }
  ~StopSignalScope() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

std::string csv_header(std::size_t reward_size, const std::vector<std::string>& metrics) {
  std::string h = "env_steps,episodes,tau_1,mean_scalarised_return";
  for (std::size_t m = 0; m < reward_size; ++m) h += fmt::format(",mean_return_{}", m + 1);
  for (const auto& name : metrics) h += "," + name;
  return h + ",elapsed_s\n";
}

std::string csv_row(std::uint64_t steps, std::uint64_t episodes, const Evaluation& e,
                    double elapsed_s) {
  std::string r = fmt::format("{},{},{:.17g},{:.17g}", steps, episodes, e.weights.front(),
                              e.mean_scalarised_return);
  for (double v : e.mean_reward_sum) r += fmt::format(",{:.17g}", v);
  for (double v : e.metric_means) r += fmt::format(",{:.17g}", v);
  return r + fmt::format(",{:.3f}\n", elapsed_s);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A resumed run must go on with the hyper-parameters it started with: the checkpoint's
// configuration (keys it predates at their defaults) against the one built now.
void check_same_config(const nlohmann::json& state, const nlohmann::json& run_info,
                       const fs::path& checkpoint_dir) {
  if (!state.contains("config") || !run_info.contains("config")) return;
  const nlohmann::json then = config_to_json(config_from_json(state.at("config")));
  const nlohmann::json& now = run_info.at("config");
  for (auto it = now.begin(); it != now.end(); ++it)
    if (then.contains(it.key()) && then.at(it.key()) != it.value())
      throw std::invalid_argument(fmt::format(
          "--resume: agent parameter {} is {} now but {} in {}: resume with the scenario and "
          "--set options the run started with",
          it.key(), it.value().dump(), then.at(it.key()).dump(), checkpoint_dir.string()));
}

}  // namespace

EpisodeSummary run_agent_episode(Agent& agent, TrainingEnvironment& env, std::uint64_t seed,
                                 bool training, std::uint64_t* env_steps,
                                 const std::function<bool()>& should_stop) {
  EpisodeSummary summary;
  summary.seed = seed;
  summary.reward_sum.assign(env.reward_size(), 0.0);
  summary.metric_means.assign(env.metric_names().size(), 0.0);
  agent.begin_episode(seed, training);
  std::vector<double> observation = env.reset(seed);
  for (;;) {
    std::vector<double> action = agent.act(observation, training);
    TrainingStep step = env.step(action);
    for (std::size_t m = 0; m < summary.reward_sum.size(); ++m)
      summary.reward_sum[m] += step.result.reward[m];
    for (std::size_t k = 0; k < summary.metric_means.size(); ++k)
      summary.metric_means[k] += step.metrics[k];
    ++summary.steps;
    const bool done = step.result.done();
    if (training) {
      agent.observe(Transition{observation, std::move(action), step.reward_to_learn(),
                               step.result.observation, step.result.terminated,
                               step.result.truncated});
      ++*env_steps;
      agent.maybe_update(*env_steps);
    }
    observation = std::move(step.result.observation);
    if (done) break;
    if (should_stop && should_stop()) {
      for (double& v : summary.metric_means) v /= double(summary.steps);
      return summary;  // cut short: the caller does not end the episode
    }
  }
  for (double& v : summary.metric_means) v /= double(summary.steps);
  summary.completed = true;
  agent.end_episode(summary.reward_sum);
  return summary;
}

std::vector<std::uint64_t> evaluation_seeds(std::size_t count, std::uint64_t base) {
  std::vector<std::uint64_t> seeds(count);
  for (std::size_t k = 0; k < count; ++k) seeds[k] = derive_seed(base, "evaluation", k);
  return seeds;
}

nlohmann::json read_trainer_json(const fs::path& path) {
  if (!fs::exists(path))
    throw std::invalid_argument(path.string() + " is missing (not a training checkpoint?)");
  try {
    return nlohmann::json::parse(read_text(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path.string() + " is corrupt: " + e.what());
  }
}

std::vector<std::uint64_t> validation_seeds(std::size_t count, std::uint64_t base) {
  std::vector<std::uint64_t> seeds(count);
  for (std::size_t k = 0; k < count; ++k) seeds[k] = derive_seed(base, "validation", k);
  return seeds;
}

Evaluation evaluate_agent(Agent& agent, TrainingEnvironment& env,
                          const std::vector<std::uint64_t>& seeds,
                          const std::vector<double>& weights) {
  if (seeds.empty()) throw std::invalid_argument("evaluation needs at least one episode");
  const std::vector<double> saved = agent.weights();
  Evaluation e;
  e.mean_reward_sum.assign(env.reward_size(), 0.0);
  e.metric_means.assign(env.metric_names().size(), 0.0);
  for (std::uint64_t seed : seeds) {
    if (!weights.empty()) agent.set_weights(weights);
    e.episodes.push_back(run_agent_episode(agent, env, seed, false));
    e.weights = agent.weights();
    const EpisodeSummary& s = e.episodes.back();
    for (std::size_t m = 0; m < s.reward_sum.size(); ++m) e.mean_reward_sum[m] += s.reward_sum[m];
    for (std::size_t k = 0; k < s.metric_means.size(); ++k) e.metric_means[k] += s.metric_means[k];
  }
  for (double& v : e.mean_reward_sum) v /= double(seeds.size());
  for (double& v : e.metric_means) v /= double(seeds.size());
  e.mean_scalarised_return = scalarise(e.mean_reward_sum, e.weights);
  if (!weights.empty()) agent.set_weights(saved);
  return e;
}

TrainingResult train(Agent& agent, TrainingEnvironment& env, const TrainerOptions& options) {
  if (options.eval_every_episodes == 0 || options.eval_episodes == 0)
    throw std::invalid_argument("train: eval_every_episodes and eval_episodes must be > 0");
  const bool files = !options.out_dir.empty();
  const fs::path checkpoint_dir = options.out_dir / "checkpoint";
  const fs::path csv_path = options.out_dir / "evaluations.csv";
  const bool selecting = options.validation_episodes > 0;
  const fs::path best_dir = options.out_dir / "best";
  const fs::path validation_csv_path = options.out_dir / "validation.csv";
  TrainingResult result;
  std::string csv = csv_header(env.reward_size(), env.metric_names());
  std::string validation_csv = "env_steps,episodes,validation_score,best\n";
  double elapsed_before = 0.0;

  if (options.resume) {
    if (!files) throw std::invalid_argument("--resume needs --out");
    agent.load(checkpoint_dir);
    const auto state = read_trainer_json(checkpoint_dir / "trainer.json");
    if (state.at("env") != env.name())
      throw std::invalid_argument(fmt::format("--resume: the checkpoint was trained on {}, not {}",
                                              state.at("env").get<std::string>(), env.name()));
    check_same_config(state, options.run_info, checkpoint_dir);
    result.env_steps = state.at("env_steps").get<std::uint64_t>();
    result.episodes = state.at("episodes").get<std::uint64_t>();
    elapsed_before = state.value("elapsed_s", 0.0);
    if (fs::exists(csv_path)) csv = read_text(csv_path);
    const fs::path best_json = best_dir / "trainer.json";
    if (selecting && fs::exists(best_json)) {
      const auto best = read_trainer_json(best_json);
      try {
        result.best_validation_score = best.at("validation_score").get<double>();
        result.best_at_env_steps = best.at("env_steps").get<std::uint64_t>();
      } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(best_json.string() + " is corrupt: " + e.what());
      }
    }
    if (selecting && fs::exists(validation_csv_path))
      validation_csv = read_text(validation_csv_path);
  } else if (files) {
    fs::create_directories(options.out_dir);
    // A fresh run must not leave another run's best snapshot beside its own checkpoint.
    fs::remove_all(best_dir);
    fs::remove(validation_csv_path);
  }

  const auto started = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return elapsed_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  auto save_to = [&](const fs::path& dir, const nlohmann::json& extra) {
    if (!files) return;
    agent.save(dir);
    nlohmann::json state = options.run_info;
    state.update(nlohmann::json{{"env", env.name()},
                                {"scenario", options.scenario_path},
                                {"algorithm", agent.algorithm()},
                                {"seed", options.seed},
                                {"env_steps", result.env_steps},
                                {"episodes", result.episodes},
                                {"eval_seed_base", options.eval_seed_base},
                                {"elapsed_s", elapsed()}});
    state.update(extra);
    write_file_atomically(dir / "trainer.json", state.dump(2) + "\n");
  };
  auto save = [&] { save_to(checkpoint_dir, nlohmann::json::object()); };
  const std::vector<std::uint64_t> seeds =
      evaluation_seeds(options.eval_episodes, options.eval_seed_base);
  const std::vector<std::uint64_t> held_out =
      validation_seeds(options.validation_episodes, options.eval_seed_base);
  detail::ProgressBar progress(options.total_steps, result.env_steps, options.progress);
  auto evaluate = [&] {
    std::vector<std::vector<double>> sweep = options.eval_weights;
    if (sweep.empty()) sweep.push_back({});
    for (const auto& w : sweep) {
      Evaluation e = evaluate_agent(agent, env, seeds, w);
      e.at_env_steps = result.env_steps;
      e.at_episodes = result.episodes;
      csv += csv_row(result.env_steps, result.episodes, e, elapsed());
      const bool has_f = e.metric_means.size() >= 2;
      progress.set_evaluation(e.mean_scalarised_return,
                              has_f ? e.metric_means[0] : std::numeric_limits<double>::quiet_NaN(),
                              has_f ? e.metric_means[1] : std::numeric_limits<double>::quiet_NaN());
      result.evaluations.push_back(std::move(e));
    }
    if (files) write_file_atomically(csv_path, csv);
    if (!selecting) return;
    double score = 0.0;
    for (const auto& w : sweep) {
      const Evaluation v = evaluate_agent(agent, env, held_out, w);
      score += scalarise(v.mean_reward_sum,
                         options.selection_weights.empty() ? v.weights : options.selection_weights);
    }
    score /= double(sweep.size());
    const bool best =
        std::isnan(result.best_validation_score) || score > result.best_validation_score;
    if (best) {
      result.best_validation_score = score;
      result.best_at_env_steps = result.env_steps;
      save_to(best_dir,
              {{"validation_score", score}, {"validation_episodes", options.validation_episodes}});
    }
    validation_csv +=
        fmt::format("{},{},{:.17g},{}\n", result.env_steps, result.episodes, score, int(best));
    if (files) write_file_atomically(validation_csv_path, validation_csv);
  };

  std::optional<StopSignalScope> signals;
  if (options.handle_signals) signals.emplace();
  std::uint64_t last_checkpoint = result.env_steps;
  std::uint64_t last_evaluated_episode = result.episodes;
  auto stopping = [&] { return options.handle_signals && stop_requested().load(); };
  auto should_stop = [&] {
    progress.update(result.env_steps, result.episodes);
    return stopping() || result.env_steps >= options.total_steps;
  };
  while (result.env_steps < options.total_steps && !stopping()) {
    const std::uint64_t seed = derive_seed(options.seed, "train-episode", result.episodes);
    const EpisodeSummary episode =
        run_agent_episode(agent, env, seed, true, &result.env_steps, should_stop);
    if (!episode.completed) break;
    ++result.episodes;
    if (options.on_episode) options.on_episode(result.episodes, result.env_steps, episode);
    if (result.episodes % options.eval_every_episodes == 0) {
      evaluate();
      last_evaluated_episode = result.episodes;
    }
    if (result.env_steps - last_checkpoint >= options.checkpoint_every_steps) {
      save();
      last_checkpoint = result.env_steps;
    }
    progress.update(result.env_steps, result.episodes);
  }
  result.interrupted = stopping();
  if (!result.interrupted && last_evaluated_episode != result.episodes) evaluate();
  save();
  progress.update(result.env_steps, result.episodes, true);
  progress.finish();
  return result;
}

}  // namespace ssmc::drl
