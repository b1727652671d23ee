
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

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
    std::istringstream row(line);
    std::string steps, episodes, score, flag;
    std::getline(row, steps, ',');
    std::getline(row, episodes, ',');
    std::getline(row, score, ',');
    std::getline(row, flag, ',');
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

  // A resume reads the best score back; a corrupt record is named, not half-read.
  std::ofstream(out / "best" / "trainer.json") << "{\"validation_score\": ";
  o.resume = true;
  o.total_steps = 2200;
  auto resumed = make_agent(tiny(), 3, 1, 1);
  CHECK_THROWS_WITH(train(*resumed, *env, o), Catch::Contains("best/trainer.json is corrupt"));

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
