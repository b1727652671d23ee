#pragma once
// The train loop shared by every agent: seeded training episodes, gradient updates as the agent
// schedules them, evaluation every N episodes on fixed evaluation seeds (written to
// evaluations.csv), periodic atomic checkpoints, resume, and a clean stop on SIGINT/SIGTERM that
// saves a checkpoint first. Output folder layout (docs/drl.md):
//   DIR/checkpoint/        the agent (checkpoint.hpp) plus trainer.json (counters, env, seeds)
//   DIR/evaluations.csv    one row per evaluation and weight
//   DIR/best/              with validation episodes: the snapshot with the best validation
//                          score (same layout as DIR/checkpoint, plus the score in trainer.json)
//   DIR/validation.csv     with validation episodes: one row per evaluation
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssmc/drl/agent.hpp"
#include "ssmc/drl/training_environment.hpp"
#include "ssmc/evaluation_seeds.hpp"

namespace ssmc::drl {

struct EpisodeSummary {
  std::uint64_t seed = 0;
  std::size_t steps = 0;
  std::vector<double> reward_sum;    // per objective
  std::vector<double> metric_means;  // per environment metric (f1, f2 on ssmc)
  bool completed = false;            // false when cut short by should_stop
  // Training episodes: the agent's updates during it (UpdateStats), their losses summed.
  std::size_t updates = 0, gradient_steps = 0;
  std::map<std::string, double> loss_sums;
};

// Plays one episode. training = true explores and lets the agent observe and update;
// `on_step` (may be empty) is called after every step with the running step count.
EpisodeSummary run_agent_episode(Agent& agent, TrainingEnvironment& env, std::uint64_t seed,
                                 bool training, std::uint64_t* env_steps = nullptr,
                                 const std::function<bool()>& should_stop = {});

// The fixed evaluation and validation seeds (ssmc/evaluation_seeds.hpp).
using ssmc::evaluation_seeds;
using ssmc::validation_seeds;

// DIR/checkpoint/trainer.json or DIR/best/trainer.json; throws std::invalid_argument naming the
// file when it is missing or not valid JSON.
nlohmann::json read_trainer_json(const std::filesystem::path& path);

struct Evaluation {
  std::uint64_t at_env_steps = 0;  // training steps and episodes when it was taken (train())
  std::uint64_t at_episodes = 0;
  std::vector<double> weights;
  std::vector<double> mean_reward_sum;  // per objective, over the episodes
  double mean_scalarised_return = 0.0;  // with `weights`
  std::vector<double> metric_means;
  std::vector<EpisodeSummary> episodes;
};

// Greedy (explore = false) episodes on the given seeds with the agent's weights fixed to `weights`
// where the agent allows it (weight-conditioned agents); other agents keep their own.
Evaluation evaluate_agent(Agent& agent, TrainingEnvironment& env,
                          const std::vector<std::uint64_t>& seeds,
                          const std::vector<double>& weights = {});

struct TrainerOptions {
  std::uint64_t total_steps = 20000;
  std::uint64_t seed = 1;
  std::size_t eval_every_episodes = 10;
  std::size_t eval_episodes = 10;
  std::uint64_t eval_seed_base = kEvaluationSeedBase;
  std::uint64_t checkpoint_every_steps = 10000;
  std::filesystem::path out_dir;  // empty: no files at all (tests)
  bool resume = false;
  bool progress = true;
  // Weights evaluated at each evaluation; empty: the agent's own. Weight-conditioned runs pass
  // a sweep of tau_1 so each evaluation traces a front.
  std::vector<std::vector<double>> eval_weights;
  // Model selection (early stopping on held-out seeds): with validation_episodes > 0 every
  // evaluation also plays that many greedy episodes on validation_seeds() and keeps the agent
  // with the best score in DIR/best. The score is the mean return scalarised with
  // `selection_weights` (empty: the weights the agent evaluates with), averaged over
  // eval_weights when those are given.
  std::size_t validation_episodes = 0;
  std::vector<double> selection_weights;
  std::string scenario_path;  // recorded in trainer.json for `ssmc evaluate`
  nlohmann::json run_info = nlohmann::json::object();  // merged into trainer.json (the CLI: config)
  // SIGINT/SIGTERM stop training cleanly (checkpoint, then return). Sweeps turn this off: there
  // the signal ends the process and the result store keeps every finished cell.
  bool handle_signals = true;
  // Called after every completed training episode with its 1-based index and the step count.
  std::function<void(std::uint64_t episode, std::uint64_t env_steps, const EpisodeSummary&)>
      on_episode;
  // Called at each stage of writing a checkpoint or best snapshot ("agent saved", "trainer.json
  // written", "published"): the tests throw from it to crash a save halfway.
  std::function<void(const char* stage)> on_checkpoint_stage;
};

struct TrainingResult {
  std::uint64_t env_steps = 0;
  std::uint64_t episodes = 0;
  bool interrupted = false;
  std::vector<Evaluation> evaluations;  // of this run (not those before a resume)
  // With validation episodes: the best score so far (including before a resume) and when the
  // snapshot in DIR/best was taken; NaN and 0 without.
  double best_validation_score = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t best_at_env_steps = 0;
};

// Runs until options.total_steps environment steps in total (counting those before a resume).
TrainingResult train(Agent& agent, TrainingEnvironment& env, const TrainerOptions& options);

// Set by the SIGINT/SIGTERM handler that train() installs while it runs.
std::atomic<bool>& stop_requested();

}  // namespace ssmc::drl
