#pragma once
// The `offline` cell kind: a solver of ssmc::solvers on the SSMCMOP of (scenario, seed), in the
// mode of its `mode` option (clairvoyant, the default, or planned; solvers/offline_mode.hpp).
#include <string>
#include <vector>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/experiments/cell_result.hpp"
#include "ssmc/parameter_table.hpp"
#include "ssmc/solvers/options.hpp"

namespace ssmc::experiments::detail {

// Every option of an offline cell, declared once: the solver's (SolverOptions::describe, with
// each algorithm's own table) and the cell's mode, Hessian and warm start. The cell-kind registry
// lists these keys, and the one option reader (ssmc/option_reader.hpp) reads a cell's options
// into them.
struct OfflineCellOptions {
  solvers::SolverOptions solver;
  std::string mode = "clairvoyant";
  std::string hessian = "exact";
  bool warm_start = true;
  void describe(FieldList& fields);
};

// The cell's options read and checked (std::invalid_argument naming the cell and the rule).
OfflineCellOptions offline_cell_options(const Cell& cell);
// The declarations as the cell-kind registry's option list.
std::vector<OptionSpec> offline_option_specs();
// The declarations with their defaults and ranges, as Markdown tables.
std::string offline_option_tables();

std::vector<std::string> offline_solver_names();
// Throws std::invalid_argument for an unknown mode, before any cell runs.
void check_offline_cell(const Cell& cell);
// The front holds every returned point, played on the realised episode and judged by the one
// feasibility rule. The episode metrics (f1, f2, violations, trajectory) are those of the played
// front's knee — the feasible row nearest the ideal after min-max normalisation. Metric
// offline_mode_planned is 1 in planned mode, 0 in clairvoyant mode.
CellResult run_offline_cell(const Cell& cell);

}  // namespace ssmc::experiments::detail
