// The drl cell kind: an agent trained inside a sweep, its learning curves, evaluations, front and
// played trajectory in the result store, reproducible across worker counts.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "helpers.hpp"
#include "ssmc/drl/agent_config.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/detail/drl_cell_options.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/sqlite.hpp"

#include <sqlite3.h>
#include "ssmc/experiments/sweep.hpp"

using namespace ssmc::experiments;
using namespace ssmc::experiments::testing;

namespace {

// Small budgets: 15 episodes of 40 slots, updates from step 200 (the test runs the sweep twice).
const std::string drl_study = R"(
name = "drl-cells"
description = "drl cell kind test"
seeds = [1, 2]
[budget]
episodes = 15
evaluation_every = 5
evaluation_episodes = 1
[[solver]]
kind = "drl"
name = "sac"
[solver.options]
agent = { warmup_steps = 200 }
[[solver]]
kind = "drl"
name = "transsac"
[solver.options]
agent = { warmup_steps = 200 }
[[solver]]
kind = "drl"
name = "ppo"
[solver.options]
agent = { ppo = { rollout_steps = 200, epochs = 2 } }
[[solver]]
kind = "drl"
name = "sac"
label = "sac-conditioned"
[solver.options]
weight_conditioned = true
weight = 0.25
agent = { warmup_steps = 200 }
)";

long long count(detail::Connection& db, const std::string& sql) {
  auto st = db.prepare(sql);
  REQUIRE(st.step());
  return st.integer(0);
}

}  // namespace

TEST_CASE("drl cells store curves, evaluations, a front and the played trajectory", "[drl_cell]") {
  TempDir dir("drl-cell");
  const Study study = parse_study(drl_study, "drl.toml", StudyVariant::full);
  SweepOptions options;
  options.jobs = 2;
  const SweepSummary summary = run_sweep(study, dir / "two.db", options);
  REQUIRE(summary.done == 8);
  REQUIRE(summary.failed == 0);

  detail::Connection db(dir / "two.db", SQLITE_OPEN_READONLY);
  // 15 training episodes per run; evaluations after episodes 5, 10 and 15.
  CHECK(count(db, "SELECT COUNT(*) FROM curves WHERE curve = 'training_return'") == 8 * 15);
  CHECK(count(db, "SELECT COUNT(*) FROM curves WHERE curve = 'evaluation_return'") == 8 * 3);
  CHECK(count(db, "SELECT COUNT(*) FROM evaluations") == 8 * 3);
  CHECK(count(db, "SELECT COUNT(*) FROM evaluations WHERE episode = 15 AND step = 600") == 8);
  CHECK(count(db, "SELECT COUNT(*) FROM trajectories") == 8);
  CHECK(count(db, "SELECT COUNT(*) FROM metrics WHERE name = 'train_steps' AND value = 600") == 8);
  CHECK(count(db, "SELECT COUNT(*) FROM metrics WHERE name = 'slots' AND value = 40") == 8);
  // A fixed-weight agent gives one point at its weight; the weight-conditioned one a front over
  // tau_1 = 0, 0.1, ..., 1 and its own 0.25.
  CHECK(count(db,
              "SELECT COUNT(*) FROM fronts JOIN runs USING(run_key) WHERE solver = 'sac' AND "
              "weight = 0.5") == 2);
  CHECK(count(db,
              "SELECT COUNT(*) FROM fronts JOIN runs USING(run_key) WHERE solver = "
              "'sac-conditioned'") == 2 * 12);
  CHECK(count(db,
              "SELECT COUNT(*) FROM metrics JOIN runs USING(run_key) WHERE solver = "
              "'sac-conditioned' AND metrics.name = 'weight_tau_1' AND value = 0.25") == 2);

  // Concurrent cells initialise their networks from LibTorch's one global generator: the content
  // must not depend on how many run at once.
  options.jobs = 1;
  run_sweep(study, dir / "one.db", options);
  CHECK(canonical_dump(dir / "one.db") == canonical_dump(dir / "two.db"));
}

TEST_CASE("drl cell options are checked before any cell runs", "[drl_cell]") {
  auto cells_of = [](const std::string& solver) {
    return expand_cells(parse_study(
        "name = \"bad\"\nseeds = [1]\n[budget]\nepisodes = 1\n[[solver]]\nkind = \"drl\"\n" +
            solver,
        "bad.toml", StudyVariant::full));
  };
  CHECK_THROWS_WITH(cells_of("name = \"a2c\"\n"), Catch::Contains("a2c"));
  CHECK_THROWS_WITH(cells_of("name = \"sac\"\n[solver.options]\nagent = { warmup = 3 }\n"),
                    Catch::Contains("solver 'sac': option: agent.warmup: unknown key") &&
                        Catch::Contains("warmup_steps"));
  CHECK_THROWS_WITH(cells_of("name = \"sac\"\n[solver.options]\nagent = { batch_size = 0 }\n"),
                    Catch::Contains("batch_size") && Catch::Contains("solver 'sac'"));
  CHECK_THROWS_WITH(cells_of("name = \"sac\"\n[solver.options]\nweight = 1.5\n"),
                    Catch::Contains("weight = 1.5") && Catch::Contains("[0, 1]"));
  CHECK_THROWS_WITH(cells_of("name = \"sac\"\n[solver.options]\nepisodes = 0\n"),
                    Catch::Contains("episodes = 0"));
  CHECK_THROWS_WITH(
      cells_of(
          "name = \"sac\"\n[solver.options]\nlearning_rate = 1e-3\nactor_learning_rate = 1e-3\n"),
      Catch::Contains("option learning_rate and option actor_learning_rate both given"));
  CHECK_THROWS_WITH(
      cells_of(
          "name = \"sac\"\n[solver.options]\nhidden_width = 64\nagent = { hidden_width = 32 }\n"),
      Catch::Contains("option hidden_width and option agent.hidden_width both given"));
  CHECK_THROWS_WITH(cells_of("name = \"sac\"\n[solver.options]\nagent = { algorithm = \"td3\" }\n"),
                    Catch::Contains("option agent.algorithm: set by the cell"));
  CHECK_THROWS_WITH(cells_of("name = \"td3\"\n[solver.options]\nagent = { policy_delay = 3 }\n"),
                    Catch::Contains("agent.policy_delay: renamed agent.td3.policy_delay"));
  CHECK_THROWS_WITH(
      cells_of("name = \"td3\"\n[solver.options]\nagent = { td3 = { policy_delay = 0 } }\n"),
      Catch::Contains("solver 'td3': option: agent.td3.policy_delay = 0: must be >= 1"));
  CHECK_THROWS_WITH(cells_of("name = \"sac\"\n[solver.options]\nhidden_width = 0\n"),
                    Catch::Contains("option: hidden_width = 0: must lie in [1, 4096]"));
  CHECK(cells_of("name = \"sac\"\n").size() == 1);
  CHECK(cells_of("name = \"td3\"\n[solver.options]\nagent = { td3 = { policy_delay = 3 } }\n")
            .size() == 1);
}

// The cell's shortcuts are declared beside the agent (so that ssmc, built without it, checks
// them); their defaults and ranges must be the agent's.
TEST_CASE("the drl cell's shortcuts have the agent's defaults and ranges", "[drl_cell]") {
  ssmc::drl::AgentConfig agent;
  ssmc::FieldList agent_fields;
  agent.describe(agent_fields);
  detail::DrlCellOptions cell;
  ssmc::FieldList cell_fields;
  cell.describe(cell_fields);
  const auto value = [](const ssmc::FieldSpec& f) {
    return std::visit(
        [](auto* target) -> std::string {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, std::vector<double>>)
            return "list";
          else if constexpr (std::is_same_v<T, std::string>)
            return *target;
          else
            return fmt::format("{}", *target);
        },
        f.target);
  };
  for (const auto& [shortcut, field] :
       {std::pair{"learning_rate", "actor_learning_rate"},
        std::pair{"actor_learning_rate", "actor_learning_rate"},
        std::pair{"critic_learning_rate", "critic_learning_rate"},
        std::pair{"hidden_width", "hidden_width"}, std::pair{"soft_update", "soft_update"},
        std::pair{"weight_conditioned", "weight_conditioned"}}) {
    INFO(shortcut);
    const ssmc::FieldSpec* a = agent_fields.field(field);
    const ssmc::FieldSpec* c = cell_fields.field(shortcut);
    REQUIRE(a);
    REQUIRE(c);
    CHECK(value(*c) == value(*a));
    CHECK(c->min == a->min);
    CHECK(c->max == a->max);
    CHECK(c->min_exclusive == a->min_exclusive);
  }
  // weight = tau_1 of equal weights, the agent's default (empty weights: 1/m each).
  CHECK(agent.resolved_weights(2) == std::vector<double>{cell.weight, 1.0 - cell.weight});
}

TEST_CASE("agent tables of the budget and of a solver merge key by key", "[drl_cell]") {
  const Study study = parse_study(R"(
name = "merge"
seeds = [1]
[budget]
agent = { warmup_steps = 300, batch_size = 64 }
[[solver]]
kind = "drl"
name = "sac"
[solver.options]
agent = { gradient_steps = 2, batch_size = 32 }
)",
                                  "merge.toml", StudyVariant::full);
  const auto cells = expand_cells(study);
  REQUIRE(cells.size() == 1);
  const auto& agent = cells.front().options.at("agent");
  CHECK(agent.at("warmup_steps") == 300);
  CHECK(agent.at("gradient_steps") == 2);
  CHECK(agent.at("batch_size") == 32);  // the solver's own value wins
}
