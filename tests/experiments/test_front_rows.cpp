// One front pipeline: the same episode gives the same front row whichever way it was produced, and
// the method registry refuses unknown methods and options before any cell runs.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>

#include "helpers.hpp"
#include "ssmc/episode.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/experiments/report.hpp"
#include "ssmc/experiments/study.hpp"
#include "ssmc/experiments/sweep.hpp"
#include "ssmc/played_point.hpp"
#include "ssmc/solvers/offline_mode.hpp"
#include "ssmc/solvers/registry.hpp"
#include "ssmc/solvers/ssmcmop_setup.hpp"

using namespace ssmc;
using namespace ssmc::experiments;

namespace {

const char* study_text = R"(
name = "rows"
seeds = [4]
[[solver]]
kind = "policy"
name = "greedy"
[[solver]]
kind = "offline"
name = "mopso"
[solver.options]
budget_evaluations = 300
population = 20
[solver.grid]
mode = ["clairvoyant", "planned"]
)";

void check_same_row(const pareto::FrontPoint& a, const pareto::FrontPoint& b) {
  CHECK(a.scenario == b.scenario);
  CHECK(a.seed == b.seed);
  CHECK(a.objectives == b.objectives);
  CHECK(a.feasible == b.feasible);
  CHECK(*a.extra("violation_share") == *b.extra("violation_share"));
  CHECK(*a.extra("hard_violation_slots") == *b.extra("hard_violation_slots"));
}

}  // namespace

TEST_CASE("a policy's episode gives the same front row in a sweep cell and directly", "[rows]") {
  const auto cells = expand_cells(parse_study(study_text, "rows.toml", StudyVariant::full));
  REQUIRE(cells.size() == 3);
  REQUIRE(cells[0].solver == "greedy");
  const CellResult cell = run_cell(cells[0]);
  const EpisodeResult e = run_policy_episode(cells[0].scenario, "greedy", 4);
  const pareto::FrontPoint direct = played_front_point<pareto::FrontPoint>(
      {&e, 1}, cells[0].scenario, scenario_key(cells[0].scenario), "greedy", 4);
  REQUIRE(cell.front->points.size() == 1);
  check_same_row(cell.front->points.front(), direct);
  CHECK(cell.front->points.front().scenario == scenario_hash(default_scenario()));
  CHECK(cell.metrics.at("violation_share") == std::stod(*direct.extra("violation_share")));
}

TEST_CASE("an offline solution gives the same front rows in a sweep cell and through solve",
          "[rows]") {
  const auto cells = expand_cells(parse_study(study_text, "rows.toml", StudyVariant::full));
  for (std::size_t k : {1u, 2u}) {
    const Cell& c = cells[k];
    INFO(c.solver);
    const solvers::OfflineMode mode =
        k == 1 ? solvers::OfflineMode::clairvoyant : solvers::OfflineMode::planned;
    solvers::SolverOptions options;
    options.budget_evaluations = 300;
    options.population = 20;
    options.seed = 4;
    const solvers::SsmcmopSetup setup = solvers::make_ssmcmop_setup(c.scenario, 4, options, mode);
    const solvers::SolverResult solved = solvers::solve("mopso", setup.problem, setup.options);
    const pareto::Front direct = solvers::offline_front(solved, c.scenario, 4, mode);
    const CellResult cell = run_cell(c);
    REQUIRE(cell.front->points.size() == direct.points.size());
    for (std::size_t i = 0; i < direct.points.size(); ++i) {
      check_same_row(cell.front->points[i], direct.points[i]);
      CHECK(*cell.front->points[i].extra("mode") == solvers::to_string(mode));
    }
    CHECK(cell.metrics.at("offline_mode_planned") == (k == 2 ? 1.0 : 0.0));
  }
}

// A study of one offline solver `name` with the TOML lines of its options table.
std::string one_offline_solver(const std::string& name, const std::string& options) {
  return "name = \"bad\"\nseeds = [1]\n[[solver]]\nkind = \"offline\"\nname = \"" + name +
         "\"\n[solver.options]\n" + options + "\n";
}

TEST_CASE("unknown methods and options are refused before any cell runs, naming the known ones",
          "[rows][registry]") {
  auto refusal = [](const std::string& text) {
    try {
      expand_cells(parse_study(text, "bad.toml", StudyVariant::full));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(refusal(one_offline_solver("ipopt-magic", "")),
             Catch::Contains("ipopt-magic") && Catch::Contains("eps-ipopt"));
  CHECK_THAT(refusal(one_offline_solver("ipopt", "pointz = 3")),
             Catch::Contains("pointz") && Catch::Contains("points"));
  CHECK_THAT(refusal(one_offline_solver("ipopt", "mode = \"oracle\"")),
             Catch::Contains("oracle") && Catch::Contains("clairvoyant, planned"));
  CHECK_THAT(refusal(one_offline_solver("ipopt", "mode = \"planned\"")), Catch::Equals("no error"));
  // Options are typed: the value is checked against the declaration before any cell runs.
  CHECK_THAT(refusal(one_offline_solver("ipopt", "points = -3")),
             Catch::Contains("option points = -3: must be a non-negative integer"));
  CHECK_THAT(refusal(one_offline_solver("ipopt", "points = 2.5")),
             Catch::Contains("option points = 2.5: must be a non-negative integer"));
  CHECK_THAT(refusal(one_offline_solver("ipopt", "warm_start = 1")),
             Catch::Contains("option warm_start = 1: must be true or false"));
  CHECK_THAT(refusal(one_offline_solver("ipopt", "mode = 2")),
             Catch::Contains("option mode = 2: must be a string"));
  CHECK_THROWS_WITH(find_cell_kind("learner"),
                    Catch::Contains("'learner'") && Catch::Contains("policy, reference"));
}

TEST_CASE("the report shares every run's hypervolume against the clairvoyant front of its seed",
          "[rows][report]") {
  testing::TempDir dir("rows-report");
  SweepOptions options;
  options.jobs = 2;
  run_sweep(parse_study(study_text, "rows.toml", StudyVariant::full), dir / "r.db", options);
  write_report(dir / "r.db", dir / "out", {});
  std::ifstream csv(dir / "out" / "rows" / "hv_share.csv");
  std::map<std::string, double> share;
  std::string line;
  std::getline(csv, line);
  CHECK(line == "grid_point,solver,seed,hv,clairvoyant_hv,hv_share,f2_reference_j");
  while (std::getline(csv, line)) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    REQUIRE(fields.size() == 7);
    share[fields[1]] = std::stod(fields[5]);
    CHECK(std::stod(fields[6]) == Approx(1.1 * 168.48).epsilon(1e-3));  // 1.1 x hover energy
  }
  // The only clairvoyant run is the bound itself; the others are measured against it.
  REQUIRE(share.count("mopso[mode=clairvoyant]"));
  CHECK(share.at("mopso[mode=clairvoyant]") == 1.0);
  REQUIRE(share.count("greedy"));
  REQUIRE(share.count("mopso[mode=planned]"));
  CHECK(share.at("greedy") >= 0.0);
  CHECK(share.at("mopso[mode=planned]") >= 0.0);
  const std::string md = testing::read_bytes(dir / "out" / "rows" / "summary.md");
  CHECK_THAT(md, Catch::Contains("| mopso[mode=planned] | offline, planned | 1 |"));
  CHECK_THAT(md, Catch::Contains("| mopso[mode=clairvoyant] | offline, clairvoyant | 1 |"));
  CHECK_THAT(md, !Catch::Contains("No HV share"));
}

TEST_CASE("the hypervolume reference lies 10 % above all the UAVs hovering, for one UAV or two",
          "[rows][report]") {
  // f2 sums the UAVs' energies (appendix A), so the reference point must grow with their number:
  // with one UAV's hover energy every two-UAV point would lie beyond it.
  for (const int uavs : {1, 2}) {
    std::string text = "name = \"ref\"\nseeds = [3]\n";
    for (int k = 0; k < uavs; ++k) text += "[[scenario.uav]]\nrandom_start = true\n";
    text += "[[solver]]\nkind = \"policy\"\nname = \"hover\"\n";
    const auto cells = expand_cells(parse_study(text, "ref.toml", StudyVariant::full));
    REQUIRE(cells.size() == 1);
    REQUIRE(cells[0].scenario.uavs.size() == static_cast<std::size_t>(uavs));
    const CellResult cell = run_cell(cells[0]);
    const double hover_f2_j = cell.metrics.at("f2_energy_j");
    CHECK(hover_f2_j == Approx(uavs * 168.48).epsilon(1e-3));
    CHECK(cell.metrics.at("hv_reference_f2_energy_j") == Approx(1.1 * hover_f2_j).epsilon(1e-6));
  }
}
