// `ssmc sweep --only`: which cells a selection keeps, the errors that stop a typo from running a
// wrong sweep, and the property that makes pieces safe: a selected sweep followed by a full one
// gives the database a clean full sweep gives.
#include <catch2/catch.hpp>
#include <set>

#include "helpers.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_filter.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/sweep.hpp"

using namespace ssmc::experiments;
using namespace ssmc::experiments::testing;

namespace {

// 2 grid points x (optimal, hover, random) x seeds 1-2 = 12 cells.
std::vector<Cell> small_cells() {
  return expand_cells(
      parse_study(small_study("filter", 2, false), "filter.toml", StudyVariant::full));
}

std::vector<Cell> selected(const std::vector<std::string>& terms) {
  return select_cells(small_cells(), parse_cell_filter(terms, "--only"), "filter: --only");
}

std::string error_of(const std::vector<std::string>& terms) {
  try {
    selected(terms);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a selection (--only) keeps the cells whose values match, every condition at once",
          "[sweep][only]") {
  REQUIRE(small_cells().size() == 12);
  CHECK(selected({"solver=hover"}).size() == 4);
  CHECK(selected({"solver=hover,random"}).size() == 8);
  CHECK(selected({"kind=reference"}).size() == 4);
  CHECK(selected({"seed=2"}).size() == 6);
  // A grid value by value: -74 and -74.0 are the same number.
  const auto at_74 = selected({"radio.interference_limit_dbm=-74"});
  REQUIRE(at_74.size() == 6);
  for (const auto& cell : at_74) CHECK(cell.parameters["radio.interference_limit_dbm"] == -74);
  CHECK(selected({"radio.interference_limit_dbm=-74.0"}).size() == 6);
  const auto both = selected({"solver=random", "seed=1", "radio.interference_limit_dbm=-86"});
  REQUIRE(both.size() == 1);
  CHECK(both[0].solver == "random");
  CHECK(both[0].seed == 1);
  // The selected cells keep the keys they have in the whole study.
  std::set<std::string> keys;
  for (const auto& cell : small_cells()) keys.insert(cell.key);
  for (const auto& cell : selected({"seed=2"})) CHECK(keys.count(cell.key) == 1);
}

TEST_CASE("a selection (--only) refuses a key, a value or a term it cannot use, naming it",
          "[sweep][only]") {
  const std::string key = error_of({"solvr=hover"});
  CHECK_THAT(key, Catch::Contains("no cell has the key 'solvr'"));
  CHECK_THAT(key, Catch::Contains("radio.interference_limit_dbm"));
  const std::string value = error_of({"solver=hovr"});
  CHECK_THAT(value, Catch::Contains("solver=hovr selects no cell"));
  CHECK_THAT(value, Catch::Contains("hover, optimal, random"));
  CHECK_THAT(error_of({"seed=7"}), Catch::Contains("seed=7 selects no cell"));
  CHECK_THAT(error_of({"solver"}), Catch::Contains("'solver' is not a selection"));
  CHECK_THAT(error_of({"solver=hover,,random"}), Catch::Contains("empty value"));
  CHECK_THAT(error_of({"solver=optimal", "kind=policy"}), Catch::Contains("no cell has them all"));
}

TEST_CASE("a sweep in --only pieces ends with the database of one clean sweep", "[sweep][only]") {
  TempDir dir("only");
  const std::string text = small_study("pieces", 2, false);
  const Study study = parse_study(text, "pieces.toml", StudyVariant::full);
  SweepOptions options;
  options.jobs = 2;
  options.only =
      parse_cell_filter({"radio.interference_limit_dbm=-74", "solver=hover,optimal"}, "--only");
  const SweepSummary piece = run_sweep(study, dir / "p.db", options);
  CHECK(piece.cells == 4);
  CHECK(piece.done == 4);
  CHECK(done_runs(dir / "p.db") == 4);
  {
    // The store registers the whole study, so --status reads "4 of 12".
    ResultStore store = ResultStore::open_existing(dir / "p.db");
    const auto status = store.status();
    REQUIRE(status.size() == 1);
    CHECK(status[0].run_count == 12);
  }
  options.only = {};
  const SweepSummary rest = run_sweep(study, dir / "p.db", options);
  CHECK(rest.already_done == 4);
  CHECK(rest.done == 8);

  SweepOptions clean;
  clean.jobs = 1;
  run_sweep(study, dir / "clean.db", clean);
  CHECK(canonical_dump(dir / "p.db") == canonical_dump(dir / "clean.db"));
}
