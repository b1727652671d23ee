#pragma once
// A selection of a study's cells (`ssmc sweep --only key=v1,v2`), so that a long study can be run
// in the pieces a researcher needs first — one reading, the cheap offline solvers, one seed — and
// resumed as a whole later: the selected cells keep the keys they have in the whole study.
#include <string>
#include <vector>

#include "ssmc/experiments/cell.hpp"

namespace ssmc::experiments {

// One term: a cell is selected when its value of `key` is one of `values`.
// Keys: `solver` (the label, or the full variant label such as "ipopt[mode=planned]"), `kind`,
// `name`, `seed`, a scenario grid key ("jamming.alice_cancels"), or a solver option
// ("mode", "episodes"). Values are read as JSON where they parse (true, -74, 0.5) and as text
// otherwise, and compared by value (-74 matches -74.0).
struct CellCondition {
  std::string key;
  std::vector<std::string> values;
};

// Every condition must hold (AND); the values of one condition are alternatives (OR).
struct CellFilter {
  std::vector<CellCondition> conditions;
  bool empty() const { return conditions.empty(); }
  // "solver=ipopt,nsga2 jamming.alice_cancels=true", as the user wrote it.
  std::string describe() const;
};

// Parses "key=v1,v2" terms; throws std::invalid_argument naming the term and the rule.
CellFilter parse_cell_filter(const std::vector<std::string>& terms, const std::string& where);

// The cells of `cells` the filter selects, in their order. Throws std::invalid_argument naming
// the key when no cell has it (listing the keys there are) and naming the value when it selects
// no cell (listing the values there are), so that a typo never runs an empty or a wrong sweep.
std::vector<Cell> select_cells(const std::vector<Cell>& cells, const CellFilter& filter,
                               const std::string& where);

}  // namespace ssmc::experiments
