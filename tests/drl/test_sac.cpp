// SAC and TransSAC: determinism, checkpoint resume, weight conditioning, and the learning checks
// of issue 5 item 6 on Pendulum-v1 (mean return >= -250 over 10 evaluation episodes within 20 000
// steps for SAC and 30 000 for TransSAC).

#include <filesystem>

#include "ssmc/drl/factory.hpp"
#include "ssmc/drl/sac.hpp"
#include "ssmc/drl/trainer.hpp"
#include "ssmc/env/pendulum.hpp"
// Catch last: LibTorch may pull in glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

using namespace ssmc::drl;
namespace fs = std::filesystem;

namespace {

AgentConfig small_config(const std::string& algorithm) {
  AgentConfig c;
  c.algorithm = algorithm;
  c.seed = 5;
  c.hidden_width = 32;
  c.batch_size = 16;
  c.warmup_steps = 50;
  c.replay_capacity = 1000;
  c.transsac.model_dim = 16;
  c.transsac.window = 3;
  return c;
}

GenericTrainingEnvironment<ssmc::env::Pendulum> pendulum() {
  return {"pendulum", ssmc::env::Pendulum{}};
}

// Plays `steps` training steps from the episode with index `first_episode` and returns the
// concatenated actions of a fixed greedy probe episode afterwards.
std::vector<double> train_and_probe(Agent& agent, std::uint64_t steps, std::uint64_t& env_steps) {
  auto env = pendulum();
  std::uint64_t target = env_steps + steps;
  for (std::uint64_t episode = 0; env_steps < target; ++episode)
    run_agent_episode(agent, env, 1000 + env_steps, true, &env_steps,
                      [&] { return env_steps >= target; });
  const Evaluation e = evaluate_agent(agent, env, {42});
  return {e.mean_reward_sum.front()};
}

}  // namespace

TEST_CASE("SAC actions lie in [-1, 1] and the same seed gives the same run", "[drl][sac]") {
  for (const char* algo : {"sac", "transsac"}) {
    auto a = make_agent(small_config(algo), 3, 1, 1);
    auto b = make_agent(small_config(algo), 3, 1, 1);
    std::uint64_t sa = 0, sb = 0;
    CHECK(train_and_probe(*a, 300, sa) == train_and_probe(*b, 300, sb));
    a->begin_episode(1, true);
    for (int k = 0; k < 20; ++k) {
      const auto act = a->act(std::vector<double>{0.1 * k, -1.0, 3.0}, true);
      REQUIRE(act.size() == 1);
      CHECK(std::abs(act[0]) <= 1.0);
    }
  }
}

TEST_CASE("SAC and TransSAC checkpoints resume to the same numbers", "[drl][sac][checkpoint]") {
  for (const char* algo : {"sac", "transsac"}) {
    const fs::path dir = fs::temp_directory_path() / (std::string("ssmc_drl_resume_") + algo);
    auto first = make_agent(small_config(algo), 3, 1, 1);
    std::uint64_t steps = 0;
    train_and_probe(*first, 400, steps);
    first->save(dir);
    std::uint64_t steps_a = steps, steps_b = steps;
    const auto continued = train_and_probe(*first, 300, steps_a);
    auto second = make_agent(small_config(algo), 3, 1, 1);
    second->load(dir);
    const auto resumed = train_and_probe(*second, 300, steps_b);
    CHECK(continued == resumed);
    // Another algorithm or other sizes are refused with a clear message.
    auto other = make_agent(small_config(std::string(algo) == "sac" ? "transsac" : "sac"), 3, 1, 1);
    CHECK_THROWS_WITH(other->load(dir), Catch::Contains("written by algorithm"));
    auto wider = make_agent(small_config(algo), 4, 1, 1);
    CHECK_THROWS_WITH(wider->load(dir), Catch::Contains("observation_size"));
    AgentConfig bigger = small_config(algo);
    bigger.hidden_width = 33;
    auto reshaped = make_agent(bigger, 3, 1, 1);
    CHECK_THROWS_WITH(reshaped->load(dir), Catch::Contains("shape"));
    fs::remove_all(dir);
  }
}

TEST_CASE("a weight-conditioned agent acts on the weight it is given", "[drl][sac]") {
  AgentConfig c = small_config("sac");
  c.weight_conditioned = true;
  auto agent = make_agent(c, 3, 1, 2);
  const std::vector<double> obs = {0.3, -0.2, 1.0};
  agent->begin_episode(0, false);
  agent->set_weights(std::vector<double>{0.1, 0.9});
  const auto a1 = agent->act(obs, false);
  agent->set_weights(std::vector<double>{0.9, 0.1});
  const auto a2 = agent->act(obs, false);
  CHECK(a1 != a2);
  CHECK_THROWS_AS(agent->set_weights(std::vector<double>{0.5, 0.6}), std::invalid_argument);
  // Training episodes draw the weight from the episode seed, on the simplex.
  agent->begin_episode(7, true);
  const auto w = agent->weights();
  CHECK(w[0] + w[1] == Approx(1.0));
  agent->begin_episode(8, true);
  CHECK(agent->weights() != w);
}

TEST_CASE("TransSAC with two objectives picks its weights by the MAB", "[drl][transsac][mab]") {
  AgentConfig config = small_config("transsac");
  config.warmup_steps = 0;
  auto agent = make_agent(config, 3, 1, 2);
  auto* sac = dynamic_cast<SacAgent*>(agent.get());
  REQUIRE(sac != nullptr);
  REQUIRE(sac->mab() != nullptr);
  for (int episode = 0; episode < 60; ++episode) {
    agent->begin_episode(std::uint64_t(episode), true);
    const auto w = agent->weights();
    agent->act(std::vector<double>{0.0, 1.0, 0.0}, true);
    agent->observe(Transition{{0.0, 1.0, 0.0}, {0.0}, {w[0], 0.0}, {0.0, 1.0, 0.1}, false, true});
    // A utility that prefers tau_1 = 0.7 regardless of the arm's own scalarisation.
    agent->end_episode(std::vector<double>{w[0] == Approx(0.7) ? 1.0 : 0.0, 0.0});
  }
  CHECK(sac->mab()->arm(sac->mab()->greedy_arm())[0] == Approx(0.7));
  agent->begin_episode(99, false);
  CHECK(agent->weights()[0] == Approx(0.7));
}

TEST_CASE("TransSAC's MAB neither draws nor scores an arm in warm-up episodes",
          "[drl][transsac][mab]") {
  AgentConfig config = small_config("transsac");
  config.warmup_steps = 6;
  auto agent = make_agent(config, 3, 1, 2);
  auto* sac = dynamic_cast<SacAgent*>(agent.get());
  REQUIRE(sac->mab() != nullptr);
  auto scored = [&] {
    std::size_t n = 0;
    for (std::size_t c : sac->mab()->counts()) n += c;
    return n;
  };
  // Episodes of two steps: the first three begin inside the warm-up (env steps 0, 2, 4).
  for (int episode = 0; episode < 8; ++episode) {
    agent->begin_episode(std::uint64_t(episode), true);
    const auto w = agent->weights();
    for (int step = 0; step < 2; ++step) {
      agent->act(std::vector<double>{0.0, 1.0, 0.0}, true);
      agent->observe(
          Transition{{0.0, 1.0, 0.0}, {0.0}, {w[0], 0.0}, {0.0, 1.0, 0.1}, false, step == 1});
    }
    agent->end_episode(std::vector<double>{-100.0, -100.0});
    CHECK(scored() == std::size_t(std::max(0, episode - 2)));
  }
}

namespace {
double learned_pendulum_return(const std::string& algo, std::uint64_t steps) {
  AgentConfig c;
  c.algorithm = algo;
  c.seed = 1;
  apply_environment_defaults(c, "pendulum");
  auto env = pendulum();
  auto agent = make_agent(c, env.observation_size(), env.action_size(), env.reward_size());
  TrainerOptions o;
  o.total_steps = steps;
  o.seed = 1;
  o.eval_every_episodes = 1000000;  // only the final evaluation
  o.progress = false;
  const TrainingResult r = train(*agent, env, o);
  REQUIRE(r.evaluations.size() == 1);
  return r.evaluations.back().mean_scalarised_return;
}
}  // namespace

TEST_CASE("SAC learns Pendulum-v1 within 20 000 steps", "[drl][sac][slow]") {
  const double mean_return = learned_pendulum_return("sac", 20000);
  INFO("mean return over 10 evaluation episodes: " << mean_return);
  CHECK(mean_return >= -250.0);
}

TEST_CASE("TransSAC learns Pendulum-v1 within 30 000 steps", "[drl][transsac][slow]") {
  const double mean_return = learned_pendulum_return("transsac", 30000);
  INFO("mean return over 10 evaluation episodes: " << mean_return);
  CHECK(mean_return >= -250.0);
}
