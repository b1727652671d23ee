#include "ssmc/experiments/sweep.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/detail/cell_execution.hpp"
#include "ssmc/experiments/detail/sweep_ledger.hpp"
#include "ssmc/experiments/result_store.hpp"

namespace ssmc::experiments {

namespace {

// Each worker thread reads the database on its own connection, to skip cells that another sweep
// on the same file finished after this one started; a failure to read only costs the skip (the
// commit checks again under the write lock).
class WorkerReaders {
 public:
  explicit WorkerReaders(std::filesystem::path database) : database_(std::move(database)) {}

  // The calling thread's worker number (0, 1, ... in the order they first ask).
  std::size_t this_worker() {
    std::lock_guard lock(mutex_);
    const auto [it, added] = index_.try_emplace(std::this_thread::get_id(), 0);
    if (added) {
      it->second = index_.size() - 1;
      try {
        readers_[it->second].emplace(ResultStore::open_existing(database_, IntegrityCheck::skip));
      } catch (const std::exception&) {
      }
    }
    return it->second;
  }
  // Whether another sweep has finished the cell of `key`; false when it cannot tell.
  bool done_elsewhere(std::size_t worker, const std::string& key) {
    std::optional<ResultStore>* reader = nullptr;
    {
      std::lock_guard lock(mutex_);
      reader = &readers_[worker];  // map nodes stay put
    }
    try {
      return *reader && (*reader)->is_done(key);
    } catch (const std::exception&) {
      return false;
    }
  }

 private:
  const std::filesystem::path database_;
  std::mutex mutex_;
  std::map<std::thread::id, std::size_t> index_;
  std::map<std::size_t, std::optional<ResultStore>> readers_;
};

struct Finished {
  const Cell* cell = nullptr;
  detail::Execution execution;
  bool done_elsewhere = false;
};

SweepSummary sweep_cells(const Study& study, ResultStore& store, const SweepOptions& options) {
  const detail::SweepCells sweep = detail::cells_to_sweep(study, options);
  const std::vector<Cell>& cells = sweep.cells;
  detail::SweepLedger ledger(study, sweep, store, options);
  const std::vector<std::size_t>& pending = ledger.pending();
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs =
      std::min(options.jobs == 0 ? cores : options.jobs, std::max<std::size_t>(1, pending.size()));
  ledger.announce(fmt::format("{} worker(s)", jobs));

  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Finished> finished;
  // Set when a commit fails: a result that cannot be stored is not worth computing, so no worker
  // starts another cell (the cell a worker is running cannot be interrupted from here).
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> started{0};
  WorkerReaders readers(store.path());
  // Worker threads: Boost.Asio's pool, one task per pending cell.
  boost::asio::thread_pool pool(jobs);  // last, so that it is joined first on the way out
  for (std::size_t k = 0; k < pending.size(); ++k)
    boost::asio::post(pool, [&, k] {
      if (stop) return;
      ++started;
      const Cell& cell = cells[pending[k]];
      const std::size_t id = readers.this_worker();
      Finished f{&cell, {}, readers.done_elsewhere(id, cell.key)};
      if (!f.done_elsewhere) f.execution = detail::execute(cell, fmt::format("thread {}", id));
      {
        std::lock_guard lock(mutex);
        finished.push_back(std::move(f));
      }
      ready.notify_one();
    });

  // This thread commits the finished cells in the order they finish.
  try {
    while (ledger.committed() < pending.size()) {
      Finished f;
      {
        std::unique_lock lock(mutex);
        ready.wait(lock, [&] { return !finished.empty(); });
        f = std::move(finished.front());
        finished.pop_front();
      }
      ledger.commit(*f.cell, f.execution, f.done_elsewhere);
    }
  } catch (const std::exception& e) {
    stop = true;
    ledger.log_stopping(e, "no new cell starts");
    pool.join();  // each worker ends the cell it is running; the tasks left see `stop`
    ledger.log_stopped(started - ledger.committed(), pending.size() - started);
    throw;
  }
  pool.join();
  return ledger.finish();
}

}  // namespace

SweepSummary run_sweep(const Study& study, const std::filesystem::path& database,
                       const SweepOptions& options) {
  ResultStore store = ResultStore::open_or_create(database);
  return sweep_cells(study, store, options);
}

SweepSummary run_sweep(const Study& study, ResultStore& store, const SweepOptions& options) {
  return sweep_cells(study, store, options);
}

bool launched_under_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value && std::atoi(value) > 1) return true;
  }
  return false;
}

}  // namespace ssmc::experiments
