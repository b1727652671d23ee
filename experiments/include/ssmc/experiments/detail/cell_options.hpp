#pragma once
// Reading a cell's resolved options (study budget, solver options, option grid) into typed fields.
#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "ssmc/experiments/cell.hpp"

namespace ssmc::experiments::detail {

// Leaves `target` as it is when the cell has no such option; throws std::invalid_argument naming
// the study, the solver, the option and its value when the value has the wrong type.
template <class T>
void read_option(const Cell& cell, const std::string& key, T& target) {
  const auto it = cell.options.find(key);
  if (it == cell.options.end()) return;
  try {
    target = it->template get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(fmt::format("{}: solver '{}': option {} = {} has the wrong type",
                                            cell.experiment, cell.solver, key, it->dump()));
  }
}

}  // namespace ssmc::experiments::detail
