// Reports: confidence intervals and the files of a report.
#include <catch2/catch.hpp>
#include <fstream>

#include "helpers.hpp"
#include "ssmc/experiments/report.hpp"
#include "ssmc/experiments/sweep.hpp"
#include "ssmc/pareto/front.hpp"
#include "ssmc/pareto/statistics.hpp"

using namespace ssmc::experiments;
using namespace ssmc::experiments::testing;

TEST_CASE("95 % confidence half-width uses Student's t", "[report]") {
  using ssmc::pareto::confidence_half_width_95;  // the report's intervals (summary.csv)
  // t_{0.975, 9} = 2.262157 (any t table), so 2.262157 / sqrt(10) for std 1.
  CHECK(confidence_half_width_95(1.0, 10) == Approx(2.262157 / std::sqrt(10.0)).epsilon(1e-6));
  // t_{0.975, 1} = 12.7062.
  CHECK(confidence_half_width_95(2.0, 2) == Approx(12.7062 * 2.0 / std::sqrt(2.0)).epsilon(1e-5));
  CHECK(std::isnan(confidence_half_width_95(1.0, 1)));
}

TEST_CASE("a report holds the tables and every front, curve and trajectory", "[report]") {
  TempDir dir("report");
  const Study study = parse_study(small_study("rep", 3, false), "rep.toml", StudyVariant::full);
  SweepOptions options;
  options.jobs = 2;
  run_sweep(study, dir / "r.db", options);
  std::ostringstream console;
  ReportOptions report_options;
  report_options.console = &console;
  write_report(dir / "r.db", dir / "out", report_options);

  const std::string md = read_bytes(dir / "out" / "rep" / "summary.md");
  CHECK(console.str() == md);
  CHECK_THAT(read_bytes(dir / "out" / "index.md"), Catch::Contains("`rep`: 18 of 18 cells done"));
  for (const char* row : {"| radio.interference_limit_dbm=-86 | optimal | reference | 3 |",
                          "| radio.interference_limit_dbm=-74 | hover | policy | 3 |",
                          "| radio.interference_limit_dbm=-74 | random | policy | 3 |"})
    CHECK_THAT(md, Catch::Contains(row));
  // Without a clairvoyant offline run there is no bound to share the hypervolume of, and the
  // report says so instead of leaving the column silently empty.
  CHECK_THAT(md, Catch::Contains("No HV share: the study has no clairvoyant offline run"));
  // The random policy leaves the region: none of its runs is feasible, and the table says so.
  CHECK_THAT(md,
             Catch::Contains("| random | policy | 3 | — | ") && Catch::Contains("| 0/3 (none) |"));
  CHECK_THAT(md, Catch::Contains("### Constraint fulfilment"));
  CHECK_THAT(md, Catch::Contains("### Decision latency"));

  // One front per (grid point, policy, seed), readable by the pareto module.
  std::size_t fronts = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(dir / "out" / "rep" / "fronts")) {
    if (!entry.is_regular_file()) continue;
    ++fronts;
    const auto front = ssmc::pareto::read_front_csv(entry.path());
    CHECK(front.points.size() == 1);
  }
  CHECK(fronts == 2 * 2 * 3);
  // curves.csv: 40 slots of secrecy for the reference, of secrecy and energy for each policy.
  std::ifstream curves(dir / "out" / "rep" / "curves.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(curves, line);) ++lines;
  CHECK(lines == 1 + 2 * 3 * 40 * (1 + 2 + 2));
  CHECK(std::filesystem::exists(dir / "out" / "rep" / "trajectories" /
                                "radio.interference_limit_dbm=-74" / "hover_seed2.csv"));
  CHECK(std::filesystem::exists(dir / "out" / "rep" / "hypervolume" / "table.md"));
  CHECK(std::filesystem::exists(dir / "out" / "rep" / "summary.csv"));
}

TEST_CASE("a report refuses an experiment whose folder would be --out or above it", "[report]") {
  TempDir dir("report_hostile");
  const Study study = parse_study(small_study("rep", 1, false), "rep.toml", StudyVariant::full);
  SweepOptions options;
  options.jobs = 1;
  run_sweep(study, dir / "r.db", options);
  // The name a study may no longer have (study.cpp), as a store written by hand could hold it,
  // or as --experiment names it: refused before any file is written.
  for (const std::string name : {"..", ".", ""}) {
    INFO(name);
    ReportOptions report_options;
    report_options.experiments = {"rep", name};
    CHECK_THROWS_WITH(write_report(dir / "r.db", dir / "out" / "report", report_options),
                      Catch::Contains("not a plain folder name"));
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
}
