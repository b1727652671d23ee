#pragma once
// The registry of cell kinds: each maps a Cell to a CellResult. Adding a solver family is its own
// source file and one entry in cell_kinds.cpp.
//   policy    — a scripted policy of the environment (hover, greedy, random), one episode per seed;
//   reference — the paper's reference rates: theoretical optimum and the non-UAV approach;
//   offline   — a solver of the solver registry on the SSMCMOP of (scenario, seed);
//   drl       — a deep-RL agent trained on the environment, then evaluated.
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_result.hpp"

namespace ssmc::experiments {

// The type of a cell option's value, checked when a study is expanded (before any cell runs).
enum class OptionType {
  count,    // a non-negative integer
  real,     // any finite number
  boolean,  // true or false
  text,     // a string
  table,    // a table of key = value (the drl kind's `agent`)
};

struct OptionSpec {
  std::string name;
  OptionType type = OptionType::real;
  std::string doc;
};

// Throws std::invalid_argument "WHERE: option NAME = VALUE: RULE" when `value` is not of the
// option's type.
void check_option_value(const OptionSpec& option, const nlohmann::json& value,
                        const std::string& where);

struct CellKind {
  std::string name;
  std::string description;
  std::vector<OptionSpec> options;  // the options the kind reads, with their types
  // Empty when the kind is built; otherwise why it is not (the cells are then skipped).
  std::string unavailable;
  std::function<std::vector<std::string>()> names;  // valid solver names of the kind
  std::function<CellResult(const Cell&)> run;
  // Optional: throws std::invalid_argument for options the kind cannot run, so expand_cells
  // refuses them before the first cell starts (empty: the options are read when a cell runs).
  std::function<void(const Cell&)> check = {};
  // Optional: Markdown tables of the options the kind declares with describe() (their defaults
  // and ranges; offline: the solver's and each algorithm's, drl: the agent's), printed by
  // `ssmc options` after the option list.
  std::function<std::string()> option_tables = {};

  // The declaration of option `key`, or nullptr when the kind has no such option.
  const OptionSpec* option(std::string_view key) const;
  std::vector<std::string> option_names() const;
};

const std::vector<CellKind>& cell_kinds();
// `ssmc options`: for each kind (or the one named), its description, its options and the tables
// of declared fields, as Markdown generated from the declarations (docs/options.md is this text).
std::string options_reference(std::string_view kind = {});
// Throws std::invalid_argument listing the known kinds.
const CellKind& find_cell_kind(std::string_view name);
CellResult run_cell(const Cell& cell);

}  // namespace ssmc::experiments
