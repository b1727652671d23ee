#pragma once
// The sweep runner: expands a study into cells, skips those the database holds as done, runs the
// rest on local worker threads (or on MPI ranks) and commits each finished cell in one
// transaction from the one thread (rank) that owns the database.
#include <cstddef>
#include <filesystem>
#include <iosfwd>

#include "ssmc/experiments/cell_filter.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/study.hpp"

namespace ssmc::experiments {

struct SweepOptions {
  std::size_t jobs = 0;         // worker threads; 0: the number of cores
  std::ostream* log = nullptr;  // one line per finished cell when set
  // The database file itself is brought up to date (ResultStore::checkpoint) once the cells
  // committed since the last time took this many seconds of work together: a lost -wal file or
  // a copy of the .db file taken mid-sweep then costs at most about this much computing.
  double checkpoint_after_s = 1.0;
  // Runs only the cells this selects (`--only`); empty: every cell. The others stay as they are in
  // the database, so a later sweep without it runs what is left.
  CellFilter only;
};

struct SweepSummary {
  std::size_t cells = 0;           // cells of the grid
  std::size_t already_done = 0;    // skipped: done in the database before this sweep started
  std::size_t done = 0;            // run and committed by this sweep
  std::size_t failed = 0;          // threw; committed as failed and retried by the next sweep
  std::size_t done_elsewhere = 0;  // finished meanwhile by another sweep on the same database
  double wall_s = 0.0;
};

// Opens (or creates) `database` with ResultStore::open_or_create. A commit that fails (disk full,
// read-only, ...) stops the sweep: no worker starts another cell, the cells running finish and are
// dropped, the log says how many, and the commit's exception is rethrown.
SweepSummary run_sweep(const Study& study, const std::filesystem::path& database,
                       const SweepOptions& options);
// The same on a store the caller opened (it must be open for writing).
SweepSummary run_sweep(const Study& study, ResultStore& store, const SweepOptions& options);

// True when this process was started by mpirun/srun with more than one rank (Open MPI's
// OMPI_COMM_WORLD_SIZE or PMI_SIZE, as srun --mpi=pmi2 sets); `ssmc sweep --mpi` forces MPI.
bool launched_under_mpi();
// Whether this program was built with MPI.
bool mpi_available();
// The MPI sweep: rank 0 reads the study file, sends its text to every rank, owns the database
// and hands out cells one at a time; ranks 1..N-1 run them. Returns rank 0's summary on rank 0
// and the worker's own count (done/failed) elsewhere; `is_root` tells which.
SweepSummary run_sweep_mpi(const std::filesystem::path& study_file, StudyVariant variant,
                           const std::filesystem::path& database, const SweepOptions& options,
                           bool& is_root);

}  // namespace ssmc::experiments
