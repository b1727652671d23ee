#pragma once
// A cell is one run of a study: one grid point of the scenario, one solver variant (a [[solver]]
// with one point of its own option grid) and one seed. Its key — a hash of (experiment, grid
// point, solver variant, seed) — is what a resumed sweep skips by.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ssmc/experiments/study.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::experiments {

struct Cell {
  std::string experiment;       // Study::experiment()
  nlohmann::json parameters;    // the scenario grid point: {"radio.interference_limit_dbm": -90}
  std::string parameters_hash;  // 16 hex digits of the canonical JSON of `parameters`
  Scenario scenario;
  std::string scenario_hash;  // ssmc::scenario_hash(scenario)
  std::string kind;           // cell kind
  std::string name;           // solver name within the kind
  std::string solver;         // variant label: "transsac" or "transsac[actor_learning_rate=0.003]"
  nlohmann::json options;     // resolved options of the kind (budget and option grid applied)
  std::uint64_t seed = 0;
  std::string key;  // 16 hex digits, unique per (experiment, parameters, solver, seed)
};

// 64-bit FNV-1a of a text, as 16 hex digits (ssmc/hash.hpp): cell keys and grid-point hashes.
std::string hash_text(std::string_view text);

// Cartesian products, first axis slowest: for each scenario grid point, each solver, each point of
// its option grid, each seed. Validates every kind, name and option against the cell-kind registry
// and every grid point's scenario (std::invalid_argument / ScenarioError). Solvers whose kind is
// known but not built into this program are left out and named in `skipped` (one line each).
std::vector<Cell> expand_cells(const Study& study, std::vector<std::string>* skipped = nullptr);

// One cell outside a study (`ssmc solve`): the kind, the name and every option checked against the
// cell-kind registry as expand_cells checks a study's, before anything runs.
Cell make_cell(const std::string& experiment, const Scenario& scenario, const std::string& kind,
               const std::string& name, const nlohmann::json& options, std::uint64_t seed);

}  // namespace ssmc::experiments
