// Study files and grid expansion.
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/experiments/study.hpp"
#include "ssmc/parameter_table.hpp"

using namespace ssmc::experiments;

namespace {

const char* grid_study = R"(
name = "grid"
seeds = [3, 1, 2]
[scenario.uav_model]
energy_budget_j = 400.0
[grid]
radio.interference_limit_dbm = [-90, -82, -74]
uav_model.power_max_dbm = [18, 22]
[budget]
grid_points_xy = 9
[[solver]]
kind = "policy"
name = "hover"
[[solver]]
kind = "policy"
name = "greedy"
label = "greedy-p"
[solver.options]
grid_points_z = 2
[solver.grid]
violation_probability = [0.05, 0.2]
[quick]
seeds = [1]
[quick.grid]
uav_model.power_max_dbm = [20]
[quick.budget]
grid_points_xy = 5
)";

}  // namespace

TEST_CASE("grid expansion: cartesian products, first axis slowest, seeds innermost", "[study]") {
  const Study study = parse_study(grid_study, "grid.toml", StudyVariant::full);
  const auto cells = expand_cells(study);
  // 3 x 2 scenario points, (1 + 2) solver variants, 3 seeds.
  REQUIRE(cells.size() == 3 * 2 * 3 * 3);
  std::set<std::string> keys;
  for (const auto& c : cells) keys.insert(c.key);
  CHECK(keys.size() == cells.size());

  CHECK(cells[0].parameters.dump() ==
        R"({"radio.interference_limit_dbm":-90,"uav_model.power_max_dbm":18})");
  CHECK(cells[0].solver == "hover");
  CHECK(cells[0].seed == 3);
  CHECK(cells[2].seed == 2);
  CHECK(cells[3].solver == "greedy-p[violation_probability=0.05]");
  CHECK(cells[6].solver == "greedy-p[violation_probability=0.2]");
  // The second axis changes before the first.
  CHECK(cells[9].parameters.dump() ==
        R"({"radio.interference_limit_dbm":-90,"uav_model.power_max_dbm":22})");
  CHECK(cells[18].parameters.at("radio.interference_limit_dbm") == -82);

  // Grid values and the [scenario] overrides reach the scenario.
  const Cell& last = cells.back();
  CHECK(last.scenario.radio.interference_limit_dbm == -74.0);
  CHECK(last.scenario.uav.power_max_dbm == 22.0);
  CHECK(last.scenario.uav.energy_budget_j == 400.0);
  CHECK(last.scenario_hash == ssmc::scenario_hash(last.scenario));
  CHECK(cells[0].scenario_hash != last.scenario_hash);

  // Options: budget for the kinds that read it, the solver's own, then its grid point.
  CHECK(cells[0].options.dump() == R"({"grid_points_xy":9})");
  CHECK(cells[3].options.at("grid_points_z") == 2);
  CHECK(cells[3].options.at("violation_probability") == 0.05);
  CHECK(cells[3].options.at("grid_points_xy") == 9);
}

TEST_CASE("cell keys depend on the experiment, grid point, solver and seed only", "[study]") {
  const auto a = expand_cells(parse_study(grid_study, "grid.toml", StudyVariant::full));
  const auto b =
      expand_cells(parse_study(grid_study, "other-name-same-text.toml", StudyVariant::full));
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k].key == b[k].key);
  const auto quick = expand_cells(parse_study(grid_study, "grid.toml", StudyVariant::quick));
  CHECK(quick.front().experiment == "grid:quick");
  CHECK(quick.front().key != a.front().key);  // the quick variant is its own experiment
}

TEST_CASE("the quick variant shortens seeds and axes and overrides the budget", "[study]") {
  const Study study = parse_study(grid_study, "grid.toml", StudyVariant::quick);
  CHECK(study.experiment() == "grid:quick");
  const auto cells = expand_cells(study);
  REQUIRE(cells.size() == 3 * 1 * 3 * 1);
  for (const auto& c : cells) {
    CHECK(c.seed == 1);
    CHECK(c.scenario.uav.power_max_dbm == 20.0);
    CHECK(c.options.at("grid_points_xy") == 5);
  }
}

TEST_CASE("study errors name the file, the key and the rule", "[study]") {
  auto error_of = [](const std::string& text) {
    try {
      expand_cells(parse_study(text, "bad.toml", StudyVariant::full));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "name = \"bad\"\nseeds = [1]\n";
  const std::string hover = "[[solver]]\nkind = \"policy\"\nname = \"hover\"\n";
  CHECK_THAT(error_of(head + "[[solver]]\nkind = \"magic\"\nname = \"x\"\n"),
             Catch::Contains("cell kind 'magic' is unknown"));
  CHECK_THAT(error_of(head + "[[solver]]\nkind = \"policy\"\nname = \"hovering\"\n"),
             Catch::Contains("'hovering' is not a name of kind 'policy'"));
  CHECK_THAT(error_of(head + hover + "[solver.options]\nepisodes = 3\n"),
             Catch::Contains("option 'episodes' is not an option of cell kind 'policy'"));
  CHECK_THAT(error_of(head + hover + hover), Catch::Contains("'hover' is used twice"));
  CHECK_THAT(error_of(head + hover + "[budget]\nepisodez = 3\n"),
             Catch::Contains("'episodez' is not an option of any cell kind"));
  CHECK_THAT(error_of(head + hover + "[grid]\nradio.no_such_key = [1, 2]\n"),
             Catch::Contains("no_such_key"));
  CHECK_THAT(error_of(head + hover + "[grid]\nuav_model.power_max_dbm = [-50]\n"),
             Catch::Contains("power_max_dbm"));
  CHECK_THAT(error_of(head + hover + "[grid]\nradio.interference_limit_dbm = []\n"),
             Catch::Contains("non-empty array"));
  // A grid value is set by its key through the field table, not spliced into TOML text, where
  // this key set time.slot_count = 3 and commented the value out.
  const std::string hostile =
      error_of(head + hover + "[grid]\n\"time.slot_count = 3\\n#\" = [40]\n");
  CHECK_THAT(hostile,
             Catch::Contains("\"time.slot_count = 3\\n#\": unknown key; known keys of [time]"));
  CHECK(hostile.find('\n') == std::string::npos);
  CHECK_THAT(error_of(head + hover + "[grid]\nradio.noise_dbm = [nan]\n"),
             Catch::Contains(
                 "(grid radio.noise_dbm = nan): radio.noise_dbm = nan: must be a finite number"));
  CHECK_THAT(error_of(head + hover + "[grid]\ntime.slot_s = [inf]\n"),
             Catch::Contains("time.slot_s = inf: must be a finite number"));
  CHECK_THAT(error_of(head + hover + "[grid]\nalice.start_x_m = [3.0]\n"),
             Catch::Contains("alice.start_x_m: unknown section"));
  CHECK_THAT(error_of("name = \"bad\"\nseeds = [1, 1]\n" + hover),
             Catch::Contains("seeds must be distinct"));
  CHECK_THAT(error_of(head + hover + "colour = 3\n"), Catch::Contains("colour: unknown key"));
  CHECK_THAT(error_of(head), Catch::Contains("at least one [[solver]]"));
  try {
    parse_study(head + hover, "noquick.toml", StudyVariant::quick);
    FAIL("a study without [quick] has no quick variant");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("no [quick] table"));
  }
  CHECK_THAT(error_of(head + hover + "[paper]\ncolour = 3\n"),
             Catch::Contains("paper.colour: unknown key"));
  CHECK_THAT(error_of(head + "paper = 3\n" + hover), Catch::Contains("paper: expected a table"));
  CHECK_THROWS_WITH(parse_variant("papers", "--variant"),
                    Catch::Contains("--variant: 'papers' is not a study variant"));
}

// Equal axes or values made two cells of one key, reported as an internal error (exit 1) with the
// hash ("two cells of tiny share the key 9b95..."); the study is refused where it is read, naming
// the axis and the value.
TEST_CASE("a grid that would make two equal cells is refused naming the axis and value",
          "[study]") {
  auto error_of = [](const std::string& text, StudyVariant variant = StudyVariant::full) {
    try {
      expand_cells(parse_study(text, "tiny.toml", variant));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    } catch (const std::logic_error& e) {
      return std::string("logic_error: ") + e.what();  // not an input error: exit 1
    }
    return std::string("no error");
  };
  const std::string head = "name = \"tiny\"\nseeds = [1]\n";
  const std::string hover = "[[solver]]\nkind = \"policy\"\nname = \"hover\"\n";
  const std::string greedy = "[[solver]]\nkind = \"policy\"\nname = \"greedy\"\n";
  CHECK(error_of(head + hover + "[grid]\ntime.slot_count = [3, 3]\n") ==
        "tiny.toml: grid.time.slot_count: 3 is given twice; the values of a grid axis must be "
        "distinct");
  CHECK(error_of(head + hover + "[grid]\nname = [\"a\", \"b\", \"a\"]\n") ==
        "tiny.toml: grid.name: \"a\" is given twice; the values of a grid axis must be distinct");
  CHECK_THAT(
      error_of(head + hover + "[grid]\ntime.slot_count = [3, 4]\n\"time.slot_count\" = [5]\n"),
      Catch::StartsWith("tiny.toml: grid.time.slot_count: the axis is given twice"));
  CHECK_THAT(error_of(head + greedy + "[solver.grid]\nviolation_probability = [0.1, 0.1]\n"),
             Catch::StartsWith("tiny.toml: solver[0].grid.violation_probability: 0.1 is given "
                               "twice"));
  // 1 and "1" both label the variant greedy[x=1].
  CHECK_THAT(error_of(head + greedy + "[solver.grid]\nviolation_probability = [1, \"1\"]\n"),
             Catch::Contains("violation_probability: \"1\" is given twice"));
  CHECK_THAT(error_of(head + hover +
                          "[grid]\ntime.slot_count = [3]\n[quick]\n[quick.grid]\n"
                          "time.slot_count = [4, 4]\n",
                      StudyVariant::quick),
             Catch::StartsWith("tiny.toml: quick.grid.time.slot_count: 4 is given twice"));
  // A mistake in a variant not run is still reported.
  CHECK_THAT(error_of(head + hover + "[paper]\n[paper.grid]\ntime.slot_count = [4, 4]\n"),
             Catch::Contains("paper.grid.time.slot_count: 4 is given twice"));
  CHECK_THAT(error_of(head + hover + "[grid]\nradio.noise_dbm = [nan, nan]\n"),
             Catch::Contains("grid.radio.noise_dbm: nan is given twice"));
  // Distinct values still expand as before.
  CHECK(expand_cells(parse_study(head + hover + "[grid]\ntime.slot_count = [3, 4]\n", "t",
                                 StudyVariant::full))
            .size() == 2);
}

// scenario_file = "." was read as an empty file, so the study ran the default scenario.
TEST_CASE("a study whose scenario_file is a directory is refused", "[study]") {
  const std::string text =
      "name = \"tiny\"\nscenario_file = \".\"\nseeds = [1]\n"
      "[[solver]]\nkind = \"policy\"\nname = \"hover\"\n";
  CHECK_THROWS_WITH(
      parse_study(text, "tiny.toml", StudyVariant::full, std::filesystem::temp_directory_path()),
      Catch::Contains("cannot read the scenario file: it is a directory"));
}

TEST_CASE("the paper variant applies its own seeds and budget and has its own experiment key",
          "[study]") {
  const std::string text = R"(name = "two"
seeds = [1, 2]
[budget]
episodes = 10
[[solver]]
kind = "policy"
name = "hover"
[quick]
seeds = [1]
[paper]
seeds = [1, 2, 3, 4, 5]
[paper.budget]
episodes = 500
[paper.grid]
jamming.alice_cancels = [false, true]
)";
  const Study full = parse_study(text, "two.toml", StudyVariant::full);
  const Study paper = parse_study(text, "two.toml", StudyVariant::paper);
  const Study quick = parse_study(text, "two.toml", StudyVariant::quick);
  CHECK(full.seeds.size() == 2);
  CHECK(quick.seeds.size() == 1);
  CHECK(paper.seeds.size() == 5);
  CHECK(paper.variant_budget.at("episodes") == 500);
  CHECK(quick.variant_budget.empty());
  CHECK(paper.experiment() == "two:paper");
  CHECK(quick.experiment() == "two:quick");
  CHECK(full.experiment() == "two");
  CHECK(parse_variant("paper", "--variant") == StudyVariant::paper);
  // A variant may add a scenario axis (both readings), which the other variants do not have.
  REQUIRE(paper.grid.size() == 1);
  CHECK(paper.grid[0].key == "jamming.alice_cancels");
  CHECK(full.grid.empty());
  CHECK(quick.grid.empty());
  const auto cells = expand_cells(paper);
  REQUIRE(cells.size() == 2 * 5);
  // Grid points outermost: seeds 1-5 as printed, then seeds 1-5 with Alice cancelling.
  CHECK(cells[0].scenario.jamming.alice_cancels == false);
  CHECK(cells[5].scenario.jamming.alice_cancels == true);
}

TEST_CASE("every committed study parses and expands, full, quick and paper", "[study]") {
  const std::filesystem::path dir = std::filesystem::path(SSMC_SOURCE_DIR) / "experiments/studies";
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    INFO(entry.path().string());
    for (const StudyVariant variant :
         {StudyVariant::full, StudyVariant::quick, StudyVariant::paper}) {
      const Study study = load_study(entry.path(), variant);
      CHECK(study.experiment() == (variant == StudyVariant::full
                                       ? study.name
                                       : study.name + ":" + std::string(variant_name(variant))));
      CHECK(study.name == entry.path().stem().string());
      std::vector<std::string> skipped;
      const auto cells = expand_cells(study, &skipped);
      // Kinds not built here are left out, never silently: each is named.
      std::size_t built = 0;
      for (const auto& spec : study.solvers) built += find_cell_kind(spec.kind).unavailable.empty();
      CHECK(skipped.size() == study.solvers.size() - built);
      if (built > 0) CHECK(!cells.empty());
    }
  }
  CHECK(files == 9);
}

TEST_CASE("appendix A holds two UAVs and two eavesdroppers", "[study]") {
  const Study study = load_study(
      std::filesystem::path(SSMC_SOURCE_DIR) / "experiments/studies/appendix_a_two_uavs.toml",
      StudyVariant::quick);
  CHECK(study.base.uavs.size() == 2);
  CHECK(study.base.eves.size() == 2);
  CHECK(study.base.alices.size() == 1);
}
