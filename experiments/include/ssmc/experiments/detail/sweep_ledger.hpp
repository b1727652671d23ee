#pragma once
// The part of a sweep that the thread runner (sweep.cpp) and the MPI runner (sweep_mpi.cpp) share:
// which cells are still to run, the commit of each finished cell with its log line, the summary,
// and the messages when a failed commit stops the sweep. The runners differ only in how cells
// reach a worker and come back.
#include <chrono>
#include <cstddef>
#include <exception>
#include <string>
#include <vector>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/detail/cell_execution.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/study.hpp"
#include "ssmc/experiments/sweep.hpp"

namespace ssmc::experiments::detail {

// The cells one sweep runs: the study's (kinds not built into this program left out, each named
// on the log), then those SweepOptions::only selects (logged when it selects).
struct SweepCells {
  std::vector<Cell> cells;
  std::size_t study_cells = 0;  // the whole study's, which the store registers
};
SweepCells cells_to_sweep(const Study& study, const SweepOptions& options);

class SweepLedger {
 public:
  // Registers the experiment in `store` and finds the cells it has not finished.
  SweepLedger(const Study& study, const SweepCells& cells, ResultStore& store,
              const SweepOptions& options);

  // Indices into `cells` of the cells to run, in expansion order.
  const std::vector<std::size_t>& pending() const { return pending_; }
  // The first log line: "<experiment>: N cells, D done before, P to run on <workers>".
  void announce(const std::string& workers) const;
  // Stores one finished cell, or counts it as done by another sweep when `done_elsewhere` (a
  // worker saw it finished) or when the store already holds it; then its log line. Throws what
  // the commit throws (disk full, read-only, ...). Checkpoints the store as
  // SweepOptions::checkpoint_after_s says.
  void commit(const Cell& cell, const Execution& execution, bool done_elsewhere = false);
  // A cell skipped before it ran because another sweep finished it meanwhile.
  void skipped_elsewhere() { ++summary_.done_elsewhere; }
  std::size_t committed() const { return committed_; }
  // After a failed commit: "sweep stopping: <what>; <then>".
  void log_stopping(const std::exception& what, const std::string& then) const;
  // "sweep stopped: C committed, F finished cell(s) not stored, N cell(s) not started".
  void log_stopped(std::size_t not_stored, std::size_t not_started) const;
  // The summary, with the wall time since the ledger was made; checkpoints what is left.
  SweepSummary finish();

 private:
  void checkpoint();

  const std::vector<Cell>& cells_;
  ResultStore& store_;
  const SweepOptions& options_;
  const std::string experiment_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::vector<std::size_t> pending_;
  SweepSummary summary_;
  std::size_t committed_ = 0;
  double work_since_checkpoint_s_ = 0.0;
};

}  // namespace ssmc::experiments::detail
