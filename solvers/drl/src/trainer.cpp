#include "ssmc/drl/trainer.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "ssmc/atomic_file.hpp"
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/drl/checkpoint.hpp"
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
  nlohmann::json then;
  try {
    then = config_to_json(config_from_json(state.at("config")));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        fmt::format("{} is corrupt: {}", (checkpoint_dir / "trainer.json").string(), e.what()));
  }
  const nlohmann::json& now = run_info.at("config");
  for (auto it = now.begin(); it != now.end(); ++it)
    if (then.contains(it.key()) && then.at(it.key()) != it.value())
      throw std::invalid_argument(fmt::format(
          "--resume: agent parameter {} is {} now but {} in {}: resume with the scenario and "
          "--set options the run started with",
          it.key(), it.value().dump(), then.at(it.key()).dump(), checkpoint_dir.string()));
}

// state[key] as a T, or std::invalid_argument naming the file, the key and what it holds (a
// tampered or damaged trainer.json is named, never a raw JSON library message).
template <class T>
T trainer_field(const nlohmann::json& state, const char* key, const fs::path& file) {
  if (!state.is_object() || !state.contains(key))
    throw std::invalid_argument(fmt::format("{} is corrupt: it has no key {}", file.string(), key));
  const nlohmann::json& value = state.at(key);
  const bool fits = std::is_same_v<T, std::string>     ? value.is_string()
                    : std::is_same_v<T, std::uint64_t> ? value.is_number_unsigned()
                                                       : value.is_number();
  if (!fits)
    throw std::invalid_argument(fmt::format("{} is corrupt: key {} = {} must be {}", file.string(),
                                            key, value.dump(),
                                            std::is_same_v<T, std::string>     ? "a string"
                                            : std::is_same_v<T, std::uint64_t> ? "a count"
                                                                               : "a number"));
  return value.get<T>();
}

// The training episodes of one logging interval: their returns, the agent's updates and losses.
class TrainingInterval {
 public:
  void add(const EpisodeSummary& e, double scalarised_return) {
    ++episodes_;
    scalarised_ += scalarised_return;
    if (returns_.size() < e.reward_sum.size()) returns_.resize(e.reward_sum.size(), 0.0);
    for (std::size_t m = 0; m < e.reward_sum.size(); ++m) returns_[m] += e.reward_sum[m];
    updates_ += e.updates;
    gradient_steps_ += e.gradient_steps;
    for (const auto& [name, sum] : e.loss_sums) losses_[name] += sum;
  }
  // A checkpoint carries the open interval, so that a resumed run logs what an uninterrupted one
  // does.
  nlohmann::json to_json() const {
    return {{"episodes", episodes_},     {"updates", updates_}, {"gradient_steps", gradient_steps_},
            {"scalarised", scalarised_}, {"returns", returns_}, {"losses", losses_}};
  }
  static TrainingInterval from_json(const nlohmann::json& j, const fs::path& file) {
    TrainingInterval t;
    try {
      t.episodes_ = j.at("episodes").get<std::size_t>();
      t.updates_ = j.at("updates").get<std::size_t>();
      t.gradient_steps_ = j.at("gradient_steps").get<std::size_t>();
      t.scalarised_ = j.at("scalarised").get<double>();
      t.returns_ = j.at("returns").get<std::vector<double>>();
      t.losses_ = j.at("losses").get<std::map<std::string, double>>();
    } catch (const nlohmann::json::exception&) {
      throw std::invalid_argument(
          fmt::format("{} is corrupt: training_interval = {} is not a training log interval",
                      file.string(), j.dump().substr(0, 80)));
    }
    return t;
  }
  // Rows "env_steps,episodes,name,value" of the means since the last call; starts a new interval.
  std::string rows(std::uint64_t env_steps, std::uint64_t episodes) {
    std::string out;
    auto row = [&](const std::string& name, double value) {
      out += fmt::format("{},{},{},{:.9g}\n", env_steps, episodes, name, value);
    };
    if (episodes_ > 0) {
      const double n = static_cast<double>(episodes_);
      row("episode_return", scalarised_ / n);
      for (std::size_t m = 0; m < returns_.size(); ++m)
        row(fmt::format("episode_return_{}", m + 1), returns_[m] / n);
    }
    row("gradient_steps", static_cast<double>(gradient_steps_));
    if (updates_ > 0)
      for (const auto& [name, sum] : losses_)
        row(name == "entropy_coefficient" || name == "q_mean" ? name : "loss_" + name,
            sum / static_cast<double>(updates_));
    *this = TrainingInterval();
    return out;
  }

 private:
  std::size_t episodes_ = 0, updates_ = 0, gradient_steps_ = 0;
  double scalarised_ = 0.0;
  std::vector<double> returns_;
  std::map<std::string, double> losses_;
};

// The rows of a log CSV (first column env_steps) that were written at or before `env_steps`: the
// log as it stood when the checkpoint of that step was saved (every later row is written again by
// the resumed run).
std::string rows_up_to(const std::string& csv, std::uint64_t env_steps) {
  std::istringstream in(csv);
  std::string out, line;
  if (!std::getline(in, line)) return out;
  out = line + "\n";
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::string first = line.substr(0, line.find(','));
    std::uint64_t steps = 0;
    try {
      steps = std::stoull(first);
    } catch (const std::exception&) {
      continue;  // a torn last line of a run killed mid-write
    }
    if (steps <= env_steps) out += line + "\n";
  }
  return out;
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
      const UpdateStats stats = agent.maybe_update(*env_steps);
      if (stats.gradient_steps > 0) {
        ++summary.updates;
        summary.gradient_steps += stats.gradient_steps;
        for (const auto& [name, value] : stats.losses) summary.loss_sums[name] += value;
      }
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

nlohmann::json read_trainer_json(const fs::path& path) {
  if (!fs::exists(path))
    throw std::invalid_argument(path.string() + " is missing (not a training checkpoint?)");
  try {
    return nlohmann::json::parse(read_text(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path.string() + " is corrupt: " + e.what());
  }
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

namespace {

// One call of train(): the run's files and logs, the state a checkpoint carries, and the loop of
// training episodes with their evaluations, validation and checkpoints.
class TrainingRun {
 public:
  TrainingRun(Agent& agent, TrainingEnvironment& env, const TrainerOptions& options)
      : agent_(agent),
        env_(env),
        options_(options),
        files_(!options.out_dir.empty()),
        selecting_(options.validation_episodes > 0),
        checkpoint_dir_(options.out_dir / "checkpoint"),
        best_dir_(options.out_dir / "best"),
        csv_path_(options.out_dir / "evaluations.csv"),
        validation_csv_path_(options.out_dir / "validation.csv"),
        training_csv_path_(options.out_dir / "training.csv"),
        csv_(csv_header(env.reward_size(), env.metric_names())) {}

  TrainingResult run();

 private:
  bool checkpoint_to_resume();
  void resume();
  void start_fresh();
  double elapsed() const {
    return elapsed_before_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }
  void save_to(const fs::path& dir, const nlohmann::json& extra);
  void save() { save_to(checkpoint_dir_, nlohmann::json::object()); }
  void evaluate();
  void validate(const std::vector<std::vector<double>>& sweep);
  bool stopping() const { return options_.handle_signals && stop_requested().load(); }

  Agent& agent_;
  TrainingEnvironment& env_;
  const TrainerOptions& options_;
  const bool files_, selecting_;
  const fs::path checkpoint_dir_, best_dir_, csv_path_, validation_csv_path_, training_csv_path_;
  TrainingResult result_;
  std::string csv_;
  std::string validation_csv_ = "env_steps,episodes,validation_score,best\n";
  // The training log, one row per quantity and logging interval (every eval_every_episodes
  // training episodes): the tidy (step, tag, value) layout of scalar logs, for pandas or any plot.
  std::string training_csv_ = "env_steps,episodes,name,value\n";
  TrainingInterval interval_;
  double elapsed_before_ = 0.0;
  std::chrono::steady_clock::time_point started_;
  std::vector<std::uint64_t> seeds_, held_out_;
  std::optional<detail::ProgressBar> progress_;
};

// Whether --resume finds a checkpoint; a run stopped before its first one starts over.
bool TrainingRun::checkpoint_to_resume() {
  if (!files_) throw std::invalid_argument("--resume needs --out");
  // A file system without an atomic exchange leaves DIR/checkpoint.old for a moment
  // (publish_directory): a crash there still resumes from the previous checkpoint.
  const fs::path old = checkpoint_dir_.string() + ".old";
  if (!fs::exists(checkpoint_dir_) && fs::exists(old / "trainer.json"))
    fs::rename(old, checkpoint_dir_);
  if (fs::exists(checkpoint_dir_)) return true;
  std::cerr << fmt::format(
      "--resume: {} holds no checkpoint yet (the run stopped before its first one): "
      "starting over\n",
      options_.out_dir.string());
  return false;
}

// The agent, counters, best snapshot and logs as they were at the checkpoint: rows logged after
// it are cut, and the resumed run writes them again as the uninterrupted run did.
void TrainingRun::resume() {
  // The checkpoint is published whole, trainer.json included (save_to), so a folder without
  // it was not written by this trainer.
  const fs::path state_file = checkpoint_dir_ / "trainer.json";
  const auto state = read_trainer_json(state_file);
  agent_.load(checkpoint_dir_);
  const std::string trained_on = trainer_field<std::string>(state, "env", state_file);
  if (trained_on != env_.name())
    throw std::invalid_argument(
        fmt::format("--resume: the checkpoint was trained on {}, not {}", trained_on, env_.name()));
  check_same_config(state, options_.run_info, checkpoint_dir_);
  result_.env_steps = trainer_field<std::uint64_t>(state, "env_steps", state_file);
  result_.episodes = trainer_field<std::uint64_t>(state, "episodes", state_file);
  elapsed_before_ = state.value("elapsed_s", 0.0);
  auto cut_log = [&](const fs::path& path, std::string& log) {
    if (!fs::exists(path)) return;
    log = rows_up_to(read_text(path), result_.env_steps);
    write_file_atomically(path, log);
  };
  cut_log(csv_path_, csv_);
  const fs::path best_json = best_dir_ / "trainer.json";
  if (selecting_ && state.contains("best_at_env_steps")) {
    // The best snapshot as of the checkpoint (DIR/best may hold a later one, which the resumed
    // run reaches again and rewrites, as the uninterrupted run did).
    result_.best_at_env_steps =
        trainer_field<std::uint64_t>(state, "best_at_env_steps", state_file);
    result_.best_validation_score =
        state.contains("best_validation_score") && state.at("best_validation_score").is_null()
            ? std::numeric_limits<double>::quiet_NaN()
            : trainer_field<double>(state, "best_validation_score", state_file);
  } else if (selecting_ && fs::exists(best_json)) {
    const auto best = read_trainer_json(best_json);
    try {
      result_.best_validation_score = best.at("validation_score").get<double>();
      result_.best_at_env_steps = best.at("env_steps").get<std::uint64_t>();
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(best_json.string() + " is corrupt: " + e.what());
    }
  }
  if (selecting_) cut_log(validation_csv_path_, validation_csv_);
  if (state.contains("training_interval"))
    interval_ = TrainingInterval::from_json(state.at("training_interval"), state_file);
  cut_log(training_csv_path_, training_csv_);
}

void TrainingRun::start_fresh() {
  if (!files_) return;
  fs::create_directories(options_.out_dir);
  // A fresh run must not leave another run's best snapshot beside its own checkpoint.
  fs::remove_all(best_dir_);
  fs::remove(validation_csv_path_);
  fs::remove(training_csv_path_);
}

// The agent and its trainer.json are written into DIR.staging and published together: a crash
// at any point leaves DIR the previous checkpoint, whole, or the new one.
void TrainingRun::save_to(const fs::path& dir, const nlohmann::json& extra) {
  if (!files_) return;
  const fs::path staging = dir.string() + ".staging";
  fs::remove_all(staging);
  agent_.save(staging);
  if (options_.on_checkpoint_stage) options_.on_checkpoint_stage("agent saved");
  nlohmann::json state = options_.run_info;
  state.update(nlohmann::json{{"env", env_.name()},
                              {"scenario", options_.scenario_path},
                              {"algorithm", agent_.algorithm()},
                              {"seed", options_.seed},
                              {"env_steps", result_.env_steps},
                              {"episodes", result_.episodes},
                              {"eval_seed_base", options_.eval_seed_base},
                              {"elapsed_s", elapsed()}});
  state["training_interval"] = interval_.to_json();
  if (selecting_)
    state.update(nlohmann::json{
        {"best_at_env_steps", result_.best_at_env_steps},
        {"best_validation_score", std::isnan(result_.best_validation_score)
                                      ? nlohmann::json(nullptr)
                                      : nlohmann::json(result_.best_validation_score)}});
  state.update(extra);
  write_file_atomically(staging / "trainer.json", state.dump(2) + "\n");
  if (options_.on_checkpoint_stage) options_.on_checkpoint_stage("trainer.json written");
  publish_directory(staging, dir);
  if (options_.on_checkpoint_stage) options_.on_checkpoint_stage("published");
}

// An evaluation on the evaluation seeds at every weight of the sweep, logged; then, when
// selecting, the validation score on held-out seeds.
void TrainingRun::evaluate() {
  std::vector<std::vector<double>> sweep = options_.eval_weights;
  if (sweep.empty()) sweep.push_back({});
  for (const auto& w : sweep) {
    Evaluation e = evaluate_agent(agent_, env_, seeds_, w);
    e.at_env_steps = result_.env_steps;
    e.at_episodes = result_.episodes;
    csv_ += csv_row(result_.env_steps, result_.episodes, e, elapsed());
    const bool has_f = e.metric_means.size() >= 2;
    progress_->set_evaluation(e.mean_scalarised_return,
                              has_f ? e.metric_means[0] : std::numeric_limits<double>::quiet_NaN(),
                              has_f ? e.metric_means[1] : std::numeric_limits<double>::quiet_NaN());
    result_.evaluations.push_back(std::move(e));
  }
  if (files_) write_file_atomically(csv_path_, csv_);
  if (selecting_) validate(sweep);
}

// The validation score (mean scalarised return on held-out seeds over the sweep); the best so far
// is kept as DIR/best.
void TrainingRun::validate(const std::vector<std::vector<double>>& sweep) {
  double score = 0.0;
  for (const auto& w : sweep) {
    const Evaluation v = evaluate_agent(agent_, env_, held_out_, w);
    score += scalarise(v.mean_reward_sum,
                       options_.selection_weights.empty() ? v.weights : options_.selection_weights);
  }
  score /= double(sweep.size());
  const bool best =
      std::isnan(result_.best_validation_score) || score > result_.best_validation_score;
  if (best) {
    result_.best_validation_score = score;
    result_.best_at_env_steps = result_.env_steps;
    save_to(best_dir_,
            {{"validation_score", score}, {"validation_episodes", options_.validation_episodes}});
  }
  validation_csv_ +=
      fmt::format("{},{},{:.17g},{}\n", result_.env_steps, result_.episodes, score, int(best));
  if (files_) write_file_atomically(validation_csv_path_, validation_csv_);
}

TrainingResult TrainingRun::run() {
  if (options_.resume && checkpoint_to_resume())
    resume();
  else
    start_fresh();
  started_ = std::chrono::steady_clock::now();
  seeds_ = evaluation_seeds(options_.eval_episodes, options_.eval_seed_base);
  held_out_ = validation_seeds(options_.validation_episodes, options_.eval_seed_base);
  progress_.emplace(options_.total_steps, result_.env_steps, options_.progress);

  std::optional<StopSignalScope> signals;
  if (options_.handle_signals) signals.emplace();
  std::uint64_t last_checkpoint = result_.env_steps;
  std::uint64_t last_evaluated_episode = result_.episodes;
  auto should_stop = [&] {
    progress_->update(result_.env_steps, result_.episodes);
    return stopping() || result_.env_steps >= options_.total_steps;
  };
  while (result_.env_steps < options_.total_steps && !stopping()) {
    const std::uint64_t seed = derive_seed(options_.seed, "train-episode", result_.episodes);
    const EpisodeSummary episode =
        run_agent_episode(agent_, env_, seed, true, &result_.env_steps, should_stop);
    if (!episode.completed) break;
    ++result_.episodes;
    if (options_.on_episode) options_.on_episode(result_.episodes, result_.env_steps, episode);
    interval_.add(episode, scalarise(episode.reward_sum, agent_.weights()));
    if (result_.episodes % options_.eval_every_episodes == 0) {
      training_csv_ += interval_.rows(result_.env_steps, result_.episodes);
      if (files_) write_file_atomically(training_csv_path_, training_csv_);
      evaluate();
      last_evaluated_episode = result_.episodes;
    }
    if (result_.env_steps - last_checkpoint >= options_.checkpoint_every_steps) {
      save();
      last_checkpoint = result_.env_steps;
    }
    progress_->update(result_.env_steps, result_.episodes);
  }
  result_.interrupted = stopping();
  if (!result_.interrupted && last_evaluated_episode != result_.episodes) evaluate();
  save();
  progress_->update(result_.env_steps, result_.episodes, true);
  progress_->finish();
  return std::move(result_);
}

}  // namespace

TrainingResult train(Agent& agent, TrainingEnvironment& env, const TrainerOptions& options) {
  if (options.eval_every_episodes == 0 || options.eval_episodes == 0)
    throw std::invalid_argument("train: eval_every_episodes and eval_episodes must be > 0");
  return TrainingRun(agent, env, options).run();
}

}  // namespace ssmc::drl
