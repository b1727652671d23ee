#include <catch2/catch.hpp>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "ssmc/pareto/front.hpp"
#include "ssmc/pareto/point_files.hpp"

using namespace ssmc::pareto;

namespace {
std::string run_cli(const std::string& command_line) {
  CLI::App app("ssmc");
  std::ostringstream out;
  ssmc::cli::add_pareto_commands(app, out);
  app.parse(command_line, false);
  return out.str();
}
std::filesystem::path data_file(const std::string& name) {
  return std::filesystem::path(SSMC_TEST_DATA_DIR) / "pareto" / name;
}
}  // namespace

TEST_CASE("ssmc pareto hv on pagmo's published 2-D case (plain minimisation rows)",
          "[pareto][cli]") {
  const auto path = data_file("pagmo_hv2d_17_91.txt");
  REQUIRE(std::filesystem::exists(path));
  const std::string out = run_cli("pareto hv --ref 7,7 " + path.string());
  CHECK(std::stod(out) == Approx(17.91).epsilon(1e-14));
  CHECK(hypervolume_of_file(path, {7, 7}) == Approx(17.91).epsilon(1e-14));
  CHECK_THROWS_WITH(hypervolume_of_file(path, {5, 7}), Catch::Contains("does not bound"));
}

TEST_CASE("ssmc pareto hv reads the front format with its directions", "[pareto][cli]") {
  const auto path = data_file("example_front.csv");
  REQUIRE(std::filesystem::exists(path));
  // feasible points (secrecy, energy): (2.5, 180), (2.0, 150.25), (1.75, 140); reference (0, 200):
  // staircase areas 2.5*20 + 2.0*29.75 + 1.75*10.25 with the maximised secrecy negated
  const double expected = 2.5 * 20.0 + 2.0 * (180.0 - 150.25) + 1.75 * (150.25 - 140.0);
  CHECK(std::stod(run_cli("pareto hv --ref 0,200 " + path.string())) == Approx(expected));
  CHECK_THROWS_WITH(hypervolume_of_file(path, {2.0, 200.0}), Catch::Contains("natural units"));
}

TEST_CASE("ssmc pareto compare prints the table and writes the files", "[pareto][cli]") {
  const auto dir = std::filesystem::temp_directory_path() / "ssmc_pareto_cli_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Front a = make_ssmc_front();
  Front b = make_ssmc_front();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    for (int k = 0; k < 5; ++k) {
      FrontPoint p;
      p.scenario = "baseline";
      p.seed = seed;
      p.solver = "fast";
      p.objectives = {0.5 * k, 100.0 + 10.0 * k + 0.1 * static_cast<double>(seed)};
      a.points.push_back(p);
      p.solver = "slow";
      p.objectives = {0.5 * k, 104.0 + 10.0 * k + 0.1 * static_cast<double>(seed)};
      b.points.push_back(p);
    }
  }
  write_front_csv(dir / "fast.csv", a);
  write_front_csv(dir / "slow.csv", b);
  const std::string out = run_cli("pareto compare " + (dir / "fast.csv").string() + " " +
                                  (dir / "slow.csv").string() + " --out " + (dir / "out").string());
  CHECK(out.find("HV median [IQR]") != std::string::npos);
  CHECK(out.find("fast") < out.find("slow"));  // ranked first
  CHECK(std::filesystem::exists(dir / "out" / "table.csv"));
  CHECK(std::filesystem::exists(dir / "out" / "table.json"));
  CHECK(std::filesystem::exists(dir / "out" / "table.md"));
  CHECK_THROWS_AS(run_cli("pareto compare " + (dir / "missing.csv").string()),
                  CLI::ValidationError);
  CHECK_THROWS_AS(run_cli("pareto hv " + (dir / "fast.csv").string()), CLI::RequiredError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("ssmc pareto hv refuses inf, -inf and nan in plain rows, naming the line and value",
          "[pareto][cli]") {
  const auto dir = std::filesystem::temp_directory_path() / "ssmc_pareto_cli_nonfinite";
  std::filesystem::create_directories(dir);
  for (const std::string value : {"inf", "-inf", "nan", "-nan", "+inf", "infinity"}) {
    INFO(value);
    const auto path = dir / "points.txt";
    {
      std::ofstream out(path);
      out << "f1 f2\n1 2\n\n"
          << "3 " << value << "\n";
    }
    CHECK_THROWS_WITH(hypervolume_of_file(path, {7, 7}),
                      Catch::StartsWith(path.string() + ":4: column 2: '" + value + "'") &&
                          Catch::Contains("not a finite number"));
  }
  std::filesystem::remove_all(dir);
}
