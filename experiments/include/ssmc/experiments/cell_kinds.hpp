#pragma once
// The registry of cell kinds: each maps a Cell to a CellResult. Adding a solver family is its own
// source file and one entry in cell_kinds.cpp.
//   policy    — a scripted policy of the environment (hover, greedy, random), one episode per seed;
//   reference — the paper's reference rates: theoretical optimum and the non-UAV approach;
//   offline   — a solver of the solver registry on the SSMCMOP of (scenario, seed);
//   drl       — a deep-RL agent trained on the environment, then evaluated.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_result.hpp"

namespace ssmc::experiments {

struct CellKind {
  std::string name;
  std::string description;
  std::vector<std::string> options;  // option keys the kind reads
  // Empty when the kind is built; otherwise why it is not (the cells are then skipped).
  std::string unavailable;
  std::function<std::vector<std::string>()> names;  // valid solver names of the kind
  std::function<CellResult(const Cell&)> run;
  // Optional: throws std::invalid_argument for options the kind cannot run, so expand_cells
  // refuses them before the first cell starts (empty: the options are read when a cell runs).
  std::function<void(const Cell&)> check = {};
};

const std::vector<CellKind>& cell_kinds();
// Throws std::invalid_argument listing the known kinds.
const CellKind& find_cell_kind(std::string_view name);
CellResult run_cell(const Cell& cell);

}  // namespace ssmc::experiments
