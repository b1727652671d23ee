#include "ssmc/experiments/detail/sweep_ledger.hpp"

#include <fmt/format.h>

#include <ostream>

namespace ssmc::experiments::detail {

SweepCells cells_to_sweep(const Study& study, const SweepOptions& options) {
  std::vector<std::string> skipped;
  SweepCells sweep{expand_cells(study, &skipped), 0};
  if (options.log)
    for (const auto& line : skipped) *options.log << line << "\n";
  sweep.study_cells = sweep.cells.size();
  if (!options.only.empty()) {
    sweep.cells = select_cells(sweep.cells, options.only, study.experiment() + ": --only");
    if (options.log)
      *options.log << fmt::format("{}: --only {} selects {} of the study's {} cells\n",
                                  study.experiment(), options.only.describe(), sweep.cells.size(),
                                  sweep.study_cells);
  }
  return sweep;
}

SweepLedger::SweepLedger(const Study& study, const SweepCells& sweep, ResultStore& store,
                         const SweepOptions& options)
    : cells_(sweep.cells), store_(store), options_(options), experiment_(study.experiment()) {
  const std::vector<Cell>& cells = sweep.cells;
  store.register_experiment(study, sweep.study_cells);
  const auto done = store.done_keys(experiment_);
  summary_.cells = cells.size();
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (done.count(cells[k].key))
      ++summary_.already_done;
    else
      pending_.push_back(k);
  }
}

void SweepLedger::announce(const std::string& workers) const {
  if (!options_.log) return;
  *options_.log << fmt::format("{}: {} cells, {} done before, {} to run on {}\n", experiment_,
                               cells_.size(), summary_.already_done, pending_.size(), workers);
  options_.log->flush();
}

void SweepLedger::commit(const Cell& cell, const Execution& e, bool done_elsewhere) {
  const CellResult* result = e.result ? &*e.result : nullptr;
  const bool stored = !done_elsewhere && store_.commit(cell, result, e.record);
  if (!stored)
    ++summary_.done_elsewhere;
  else
    (e.record.done ? summary_.done : summary_.failed)++;
  ++committed_;
  if (stored) {
    work_since_checkpoint_s_ += e.record.wall_s;
    if (work_since_checkpoint_s_ >= options_.checkpoint_after_s) checkpoint();
  }
  if (!options_.log) return;
  const std::string state = !stored         ? "done by another sweep"
                            : e.record.done ? fmt::format("done in {:.2f} s", e.record.wall_s)
                                            : "FAILED: " + e.record.error;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  *options_.log << fmt::format("[{}/{}] {} {} ({}{})\n", summary_.already_done + committed_,
                               cells_.size(), describe(cell), state,
                               e.record.worker.empty() ? "" : e.record.worker + "; ",
                               progress_note(elapsed_s, committed_, pending_.size() - committed_));
  options_.log->flush();
}

void SweepLedger::checkpoint() {
  // The runs are committed whether or not this succeeds (they are in the -wal file then), so a
  // failure is said and the sweep goes on; a place that refuses writes fails the next commit.
  try {
    store_.checkpoint();
    work_since_checkpoint_s_ = 0.0;
  } catch (const std::exception& e) {
    if (options_.log) {
      *options_.log << fmt::format("checkpoint of {} failed: {}; its runs stay in the -wal file\n",
                                   store_.path().string(), e.what());
      options_.log->flush();
    }
  }
}

void SweepLedger::log_stopping(const std::exception& what, const std::string& then) const {
  if (!options_.log) return;
  *options_.log << fmt::format("sweep stopping: {}; {}\n", what.what(), then);
  options_.log->flush();
}

void SweepLedger::log_stopped(std::size_t not_stored, std::size_t not_started) const {
  if (!options_.log) return;
  *options_.log << fmt::format(
      "sweep stopped: {} committed, {} finished cell(s) not stored, {} cell(s) not started\n",
      committed_, not_stored, not_started);
  options_.log->flush();
}

SweepSummary SweepLedger::finish() {
  if (work_since_checkpoint_s_ > 0.0) checkpoint();
  summary_.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return summary_;
}

}  // namespace ssmc::experiments::detail
