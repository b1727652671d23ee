#pragma once
// Running one cell with its timing record, shared by the thread and the MPI runners.
#include <cstddef>
#include <optional>
#include <string>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_result.hpp"
#include "ssmc/experiments/result_store.hpp"

namespace ssmc::experiments::detail {

struct Execution {
  std::optional<CellResult> result;  // empty when the cell threw
  RunRecord record;
};

// Never throws for a failing cell: the exception's message goes into record.error.
Execution execute(const Cell& cell, const std::string& worker);
std::string host_name();
std::string describe(const Cell& cell);  // "greedy seed 3 {radio.interference_limit_dbm: -90}"
// "elapsed 1m05s, ETA 3m10s": the sweep's time so far and the rest at the pace of the cells run
// by this sweep (`finished` of them, `remaining` left); no ETA before the first.
std::string progress_note(double elapsed_s, std::size_t finished, std::size_t remaining);

}  // namespace ssmc::experiments::detail
