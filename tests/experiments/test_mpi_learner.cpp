// `mpirun -np 2 ssmc sweep STUDY --quick --db DB`, the command docs/experiments.md gives for MPI
// sweeps, on a study with a learner cell. `ssmc` links no LibTorch: each rank must see from its
// command line that the study needs the deep-RL program and start it before MPI_Init, since a
// process that has called MPI_Init cannot become another MPI program.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "ssmc/experiments/study.hpp"
#include "ssmc/experiments/sweep.hpp"

using namespace ssmc::experiments;
using namespace ssmc::experiments::testing;

namespace {

// A scripted policy and a learner, each on two seeds; the quick variant trains for two episodes.
const std::string learner_study = R"(
name = "mpi-learner"
seeds = [1, 2]
[budget]
episodes = 500
evaluation_every = 2
evaluation_episodes = 1
validation_episodes = 0
[[solver]]
kind = "policy"
name = "greedy"
[[solver]]
kind = "drl"
name = "sac"
[solver.options]
agent = { warmup_steps = 40 }
[quick.budget]
episodes = 2
)";

}  // namespace

TEST_CASE("mpirun -np 2 ssmc sweep of a study with a learner cell runs it on both ranks",
          "[sweep][mpi]") {
  TempDir dir("mpi-learner");
  write_text(dir / "study.toml", learner_study);
  const auto db = dir / "r.db";
  const auto command = mpirun(
      2, {SSMC_PROGRAM, "sweep", (dir / "study.toml").string(), "--quick", "--db", db.string()});
  const int rc = run(command, dir / "mpi.log");
  const std::string log = read_bytes(dir / "mpi.log");
  INFO(log);
  REQUIRE(rc == 0);
  CHECK_THAT(log, Catch::Contains("on 2 MPI rank(s), rank 0 included"));
  CHECK_THAT(log, Catch::Contains("4 cells: 0 done before, 4 run now, 0 failed"));
  CHECK(done_runs(db) == 4);
  // The same content as the quick variant swept in this process on one thread.
  SweepOptions options;
  options.jobs = 1;
  run_sweep(parse_study(learner_study, "study.toml", StudyVariant::quick), dir / "clean.db",
            options);
  CHECK(canonical_dump(db) == canonical_dump(dir / "clean.db"));
}
