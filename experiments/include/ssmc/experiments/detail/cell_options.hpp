#pragma once
// A cell kind's options, declared once by an options type's describe(FieldList&): read from a
// cell's resolved options (study budget, solver options, option grid) by the one option reader
// (ssmc/option_reader.hpp), listed for the cell-kind registry, and tabled for the docs.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/option_reader.hpp"
#include "ssmc/parameter_table.hpp"

namespace ssmc::experiments::detail {

// `options` with the cell's values read in; throws ScenarioError (a std::invalid_argument)
// "<study>: solver '<label>': option <key> = <value>: <rule>" for a wrong type or a value out of
// range, and for a key the declaration does not have.
template <class Options>
Options read_cell_options(const Cell& cell, Options options = {}) {
  FieldList fields;
  options.describe(fields);
  read_fields(cell.options, fields, "",
              fmt::format("{}: solver '{}': option", cell.experiment, cell.solver));
  return options;
}

// The declared fields (sections as tables) as the registry's option list.
std::vector<OptionSpec> option_specs(const FieldList& fields);

template <class Options>
std::vector<OptionSpec> option_specs(Options options = {}) {
  FieldList fields;
  options.describe(fields);
  return option_specs(fields);
}

// The declarations with their defaults and ranges, as a Markdown table.
template <class Options>
std::string option_table(Options options = {}) {
  FieldList fields;
  options.describe(fields);
  return "Defaults and ranges:\n\n" + fields_markdown(fields, "");
}

}  // namespace ssmc::experiments::detail
