
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ssmc/drl/checkpoint.hpp"
#include "ssmc/drl/detail/progress_bar.hpp"
#include "ssmc/drl/factory.hpp"
#include "ssmc/drl/trainer.hpp"
#include "ssmc/env/pendulum.hpp"
// Catch last: LibTorch may pull in glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

using namespace ssmc::drl;
namespace fs = std::filesystem;

namespace {

// The comma-separated fields of one line of the trainer's CSV logs (no quoting in them).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream row(line);
  for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
  return fields;
}

// Pendulum that raises SIGINT at a given step, as Ctrl-C would.
class InterruptingPendulum final : public TrainingEnvironment {
 public:
  explicit InterruptingPendulum(std::uint64_t interrupt_at) : interrupt_at_(interrupt_at) {}
  std::string name() const override { return "pendulum"; }
  std::size_t observation_size() const override { return 3; }
  std::size_t action_size() const override { return 1; }
  std::size_t reward_size() const override { return 1; }
  std::size_t max_episode_steps() const override { return 200; }
  std::vector<double> reset(std::uint64_t seed) override { return env_.reset(seed); }
  TrainingStep step(std::span<const double> action) override {
    if (++steps_ == interrupt_at_) std::raise(SIGINT);
    return {env_.step(action), {}, {}};
  }

 private:
  ssmc::env::Pendulum env_;
  std::uint64_t interrupt_at_, steps_ = 0;
};

AgentConfig tiny() {
  AgentConfig c;
  c.algorithm = "sac";
  c.hidden_width = 16;
  c.batch_size = 8;
  c.warmup_steps = 20;
  c.replay_capacity = 5000;
  return c;
}

std::size_t lines(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// An empty folder of that name under the system's temporary folder.
fs::path fresh_temp_dir(const char* name) {
  const fs::path p = fs::temp_directory_path() / name;
  fs::remove_all(p);
  return p;
}

// Files under `out`, no progress line.
TrainerOptions quiet_options(const fs::path& out, std::uint64_t total_steps,
                             std::size_t eval_every_episodes) {
  TrainerOptions o;
  o.total_steps = total_steps;
  o.eval_every_episodes = eval_every_episodes;
  o.out_dir = out;
  o.progress = false;
  return o;
}

}  // namespace

TEST_CASE("evaluation seeds are fixed and distinct", "[drl][trainer]") {
  const auto a = evaluation_seeds(10), b = evaluation_seeds(10);
  CHECK(a == b);
  CHECK(std::set<std::uint64_t>(a.begin(), a.end()).size() == 10);
}

TEST_CASE("validation seeds are fixed and apart from the evaluation seeds", "[drl][trainer]") {
  const auto v = validation_seeds(50), e = evaluation_seeds(1000);
  CHECK(v == validation_seeds(50));
  std::set<std::uint64_t> all(e.begin(), e.end());
  all.insert(v.begin(), v.end());
  CHECK(all.size() == 1050);
}

TEST_CASE("DIR/best holds the snapshot with the best validation score", "[drl][trainer]") {
  const fs::path out = fresh_temp_dir("ssmc_drl_trainer_best");
  TrainerOptions o = quiet_options(out, 2000, 1);
  o.eval_episodes = 1;
  o.validation_episodes = 2;
  o.run_info = {{"config", config_to_json(tiny())}};
  const auto env = make_training_environment("pendulum", "", tiny());
  auto agent = make_agent(tiny(), 3, 1, 1);
  const TrainingResult r = train(*agent, *env, o);

  // One validation row per evaluation; the flagged rows are the running maxima, the last of
  // them the snapshot in DIR/best.
  std::ifstream csv(out / "validation.csv");
  std::string line;
  std::getline(csv, line);
  CHECK(line == "env_steps,episodes,validation_score,best");
  double running_best = -std::numeric_limits<double>::infinity();
  std::uint64_t best_steps = 0;
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    const auto fields = csv_fields(line);
    REQUIRE(fields.size() == 4);
    const std::string &steps = fields[0], &score = fields[2], &flag = fields[3];
    const bool better = std::stod(score) > running_best;
    CHECK(flag == (better ? "1" : "0"));
    if (better) {
      running_best = std::stod(score);
      best_steps = std::stoull(steps);
    }
    ++rows;
  }
  CHECK(rows == r.evaluations.size());
  CHECK(rows == 10);
  CHECK(r.best_validation_score == Approx(running_best));
  CHECK(r.best_at_env_steps == best_steps);

  // The snapshot's record names its step and score, and the snapshot replays that score on the
  // validation seeds.
  const auto state = nlohmann::json::parse(std::ifstream(out / "best" / "trainer.json"));
  CHECK(state.at("env_steps") == best_steps);
  CHECK(state.at("validation_score").get<double>() == Approx(running_best));
  auto best = make_agent(tiny(), 3, 1, 1);
  best->load(out / "best");
  const Evaluation replay = evaluate_agent(*best, *env, validation_seeds(2));
  CHECK(replay.mean_scalarised_return == Approx(running_best).epsilon(1e-9));

  // A resume reads the best score back from the checkpoint's record; a damaged one is named, not
  // half-read.
  {
    nlohmann::json state =
        nlohmann::json::parse(std::ifstream(out / "checkpoint" / "trainer.json"));
    state["best_validation_score"] = "high";
    std::ofstream(out / "checkpoint" / "trainer.json") << state.dump();
  }
  o.resume = true;
  o.total_steps = 2200;
  auto resumed = make_agent(tiny(), 3, 1, 1);
  CHECK_THROWS_WITH(train(*resumed, *env, o),
                    Catch::Contains("checkpoint/trainer.json is corrupt: key best_validation_score "
                                    "= \"high\" must be a number"));

  // A fresh run into the same folder drops the old snapshot before it makes its own.
  o.resume = false;
  o.validation_episodes = 0;
  o.total_steps = 200;
  auto fresh = make_agent(tiny(), 3, 1, 1);
  train(*fresh, *env, o);
  CHECK_FALSE(fs::exists(out / "best"));
  CHECK_FALSE(fs::exists(out / "validation.csv"));
  fs::remove_all(out);
}

TEST_CASE("validation episodes do not change the training", "[drl][trainer]") {
  auto run = [](std::size_t validation_episodes) {
    TrainerOptions o = quiet_options({}, 1200, 2);
    o.eval_episodes = 1;
    o.validation_episodes = validation_episodes;
    const auto env = make_training_environment("pendulum", "", tiny());
    auto agent = make_agent(tiny(), 3, 1, 1);
    std::vector<double> returns;
    for (const Evaluation& e : train(*agent, *env, o).evaluations)
      returns.push_back(e.mean_scalarised_return);
    return returns;
  };
  const std::vector<double> without = run(0), with = run(2);
  CHECK(without.size() == 3);
  CHECK(with == without);
}

TEST_CASE("Ctrl-C saves a checkpoint, and --resume finishes the run", "[drl][trainer]") {
  const fs::path out = fresh_temp_dir("ssmc_drl_trainer_interrupt");
  TrainerOptions o = quiet_options(out, 1000, 2);
  o.eval_episodes = 2;
  o.checkpoint_every_steps = 400;
  {
    // The environment also plays the 2 x 200 evaluation steps after episode 2: call 1050 is
    // training step 650.
    InterruptingPendulum env(1050);
    auto agent = make_agent(tiny(), 3, 1, 1);
    const TrainingResult r = train(*agent, env, o);
    CHECK(r.interrupted);
    CHECK(r.env_steps == 650);
    CHECK(r.episodes == 3);
    CHECK(CheckpointReader(out / "checkpoint", "sac").manifest().at("env_steps") == 650);
    CHECK(lines(out / "evaluations.csv") == 2);  // header + the evaluation after episode 2
  }
  {
    InterruptingPendulum env(0);
    auto agent = make_agent(tiny(), 3, 1, 1);
    o.resume = true;
    const TrainingResult r = train(*agent, env, o);
    CHECK_FALSE(r.interrupted);
    CHECK(r.env_steps == 1000);
    CHECK(r.episodes == 4);  // the cut episode is not counted; 3 + 350 steps = 1 full + 150
    CHECK(lines(out / "evaluations.csv") >= 3);
  }
  fs::remove_all(out);
}

TEST_CASE("the progress line shows steps, episodes, evaluation and rate", "[drl][trainer]") {
  ssmc::drl::detail::ProgressBar bar(1000, 0, false);
  bar.set_evaluation(-123.4, 1.5, 60.25);
  const std::string line = bar.line(250, 3);
  CHECK_THAT(line, Catch::Contains("250/1000 steps"));
  CHECK_THAT(line, Catch::Contains("ep 3"));
  CHECK_THAT(line, Catch::Contains("eval -123"));
  CHECK_THAT(line, Catch::Contains("f1 1.5 f2 60.25"));
  CHECK_THAT(line, Catch::Contains("steps/s"));
  CHECK_THAT(line, Catch::Contains("ETA"));
}

TEST_CASE("a resumed run refuses hyper-parameters other than its own", "[drl][trainer]") {
  const fs::path out = fresh_temp_dir("ssmc_drl_trainer_resume_config");
  TrainerOptions o = quiet_options(out, 200, 100);
  AgentConfig c = tiny();
  o.run_info = {{"config", config_to_json(c)}};
  {
    InterruptingPendulum env(0);
    auto agent = make_agent(c, 3, 1, 1);
    CHECK_FALSE(train(*agent, env, o).interrupted);
  }
  o.resume = true;
  o.total_steps = 400;
  c.discount = 0.5;
  o.run_info = {{"config", config_to_json(c)}};
  InterruptingPendulum env(0);
  auto agent = make_agent(c, 3, 1, 1);
  CHECK_THROWS_WITH(train(*agent, env, o),
                    Catch::Contains("agent parameter discount is 0.5 now but 0.9 in"));
  c.discount = 0.9;
  o.run_info = {{"config", config_to_json(c)}};
  auto same = make_agent(c, 3, 1, 1);
  CHECK(train(*same, env, o).env_steps == 400);
  fs::remove_all(out);
}

namespace {

struct SimulatedCrash {};

// A log CSV without its elapsed_s column (the one wall-clock column).
std::string without_elapsed(const fs::path& path) {
  std::ifstream in(path);
  std::string out, line;
  bool timed = false;
  for (bool header = true; std::getline(in, line); header = false) {
    if (header) timed = line.size() >= 9 && line.substr(line.size() - 9) == "elapsed_s";
    const auto comma = line.rfind(',');
    out += (timed && comma != std::string::npos ? line.substr(0, comma) : line) + "\n";
  }
  return out;
}

// The manifest without the digest of tensors.pt: LibTorch writes an optimiser's parameter keys as
// memory addresses ("params/0": "0x5558..."), so that archive differs byte for byte between two
// saves of equal tensors. Its tensors are compared through the agent (actions_of) and the logs.
nlohmann::json manifest_of(const fs::path& dir) {
  nlohmann::json m = nlohmann::json::parse(std::ifstream(dir / "manifest.json"));
  m["files"].erase("tensors.pt");
  return m;
}

// The deterministic actions of the agent in `dir` on 50 fixed pendulum observations.
std::vector<double> actions_of(const fs::path& dir) {
  auto agent = make_agent(tiny(), 3, 1, 1);
  agent->load(dir);
  std::vector<double> actions;
  for (int k = 0; k < 50; ++k) {
    const double angle = 0.13 * k, velocity = -8.0 + 0.31 * k;
    const std::vector<double> observation{std::cos(angle), std::sin(angle), velocity};
    for (double a : agent->act(observation, false)) actions.push_back(a);
  }
  return actions;
}

TrainerOptions resumable_options(const fs::path& out) {
  TrainerOptions o = quiet_options(out, 1200, 1);
  o.eval_episodes = 1;
  o.validation_episodes = 1;
  o.checkpoint_every_steps = 400;
  o.handle_signals = false;
  o.run_info = {{"config", config_to_json(tiny())}};
  return o;
}

void train_pendulum(const TrainerOptions& o) {
  const auto env = make_training_environment("pendulum", "", tiny());
  auto agent = make_agent(tiny(), 3, 1, 1);
  train(*agent, *env, o);
}

}  // namespace

TEST_CASE("a run crashed anywhere, also inside a checkpoint write, resumes to the same result",
          "[drl][trainer][resume]") {
  const fs::path reference = fresh_temp_dir("ssmc_drl_resume_reference");
  train_pendulum(resumable_options(reference));
  // Checkpoints after episodes 2, 4 and 6; a best snapshot at every evaluation that improves.
  for (const char* stage : {"agent saved", "trainer.json written", "published"})
    for (int occurrence : {1, 3, 5}) {
      INFO("crash at '" << stage << "' #" << occurrence);
      const fs::path out = fresh_temp_dir("ssmc_drl_resume_crashed");
      TrainerOptions crashing = resumable_options(out);
      int seen = 0;
      crashing.on_checkpoint_stage = [&](const char* s) {
        if (std::string(s) == stage && ++seen == occurrence) throw SimulatedCrash{};
      };
      bool crashed = false;
      try {
        train_pendulum(crashing);
      } catch (const SimulatedCrash&) {
        crashed = true;
      }
      if (!crashed) continue;  // fewer saves than that
      // What is visible is always whole: a checkpoint folder has its trainer.json.
      if (fs::exists(out / "checkpoint")) CHECK(fs::exists(out / "checkpoint" / "trainer.json"));
      if (fs::exists(out / "best")) CHECK(fs::exists(out / "best" / "trainer.json"));
      TrainerOptions resumed = resumable_options(out);
      resumed.resume = true;
      train_pendulum(resumed);
      CHECK(manifest_of(out / "checkpoint") == manifest_of(reference / "checkpoint"));
      CHECK(manifest_of(out / "best") == manifest_of(reference / "best"));
      CHECK(actions_of(out / "checkpoint") == actions_of(reference / "checkpoint"));
      CHECK(actions_of(out / "best") == actions_of(reference / "best"));
      CHECK(without_elapsed(out / "evaluations.csv") ==
            without_elapsed(reference / "evaluations.csv"));
      CHECK(without_elapsed(out / "validation.csv") ==
            without_elapsed(reference / "validation.csv"));
      CHECK(without_elapsed(out / "training.csv") == without_elapsed(reference / "training.csv"));
      fs::remove_all(out);
    }
  fs::remove_all(reference);
}

TEST_CASE("resume with no checkpoint yet starts over", "[drl][trainer][resume]") {
  const fs::path out = fresh_temp_dir("ssmc_drl_resume_none");
  fs::create_directories(out);
  TrainerOptions o = resumable_options(out);
  o.total_steps = 400;
  o.resume = true;
  train_pendulum(o);
  CHECK(fs::exists(out / "checkpoint" / "trainer.json"));
  fs::remove_all(out);
}

TEST_CASE("training.csv logs returns, gradient steps and SAC's losses per interval",
          "[drl][trainer]") {
  const fs::path out = fresh_temp_dir("ssmc_drl_training_log");
  TrainerOptions o = quiet_options(out, 800, 2);
  o.eval_episodes = 1;
  train_pendulum(o);
  std::ifstream in(out / "training.csv");
  std::string line;
  std::getline(in, line);
  CHECK(line == "env_steps,episodes,name,value");
  std::set<std::string> names;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    const auto fields = csv_fields(line);
    REQUIRE(fields.size() == 4);
    names.insert(fields[2]);
    CHECK(std::isfinite(std::stod(fields[3])));
  }
  for (const char* name : {"episode_return", "episode_return_1", "gradient_steps", "loss_critic",
                           "loss_actor", "loss_alpha", "entropy_coefficient", "q_mean"})
    CHECK(names.count(name) == 1);
  CHECK(rows >= 2 * 8);  // two intervals of 2 episodes
  fs::remove_all(out);
}
