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
#include "ssmc/experiments/result_store.hpp"

namespace ssmc::experiments {

namespace {

using Clock = std::chrono::steady_clock;

SweepSummary sweep_cells(const Study& study, const std::vector<Cell>& cells, ResultStore& store,
                         const SweepOptions& options, Clock::time_point start) {
  store.register_experiment(study, cells.size());
  const auto done = store.done_keys(study.experiment());
  const std::filesystem::path database = store.path();

  SweepSummary summary;
  summary.cells = cells.size();
  std::vector<const Cell*> pending;
  for (const auto& cell : cells) {
    if (done.count(cell.key))
      ++summary.already_done;
    else
      pending.push_back(&cell);
  }
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs =
      std::min(options.jobs == 0 ? cores : options.jobs, std::max<std::size_t>(1, pending.size()));
  if (options.log)
    *options.log << fmt::format("{}: {} cells, {} done before, {} to run on {} worker(s)\n",
                                study.experiment(), cells.size(), summary.already_done,
                                pending.size(), jobs);

  struct Finished {
    const Cell* cell;
    detail::Execution execution;
    bool done_elsewhere = false;
  };
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Finished> finished;
  // Set when a commit fails: a result that cannot be stored is not worth computing, so no worker
  // starts another cell (the cell a worker is running cannot be interrupted from here).
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> started{0};

  // Worker threads: Boost.Asio's pool, one task per pending cell. Each worker reads the database
  // on its own connection, to skip cells that another sweep on the same file finished after this
  // one started; a failure to read only costs the skip (the commit checks again under the write
  // lock).
  std::mutex workers_mutex;
  std::map<std::thread::id, std::size_t> worker_index;
  std::map<std::size_t, std::optional<ResultStore>> readers;  // nodes stay put: one per worker
  auto this_worker = [&]() -> std::size_t {
    std::lock_guard lock(workers_mutex);
    const auto [it, added] = worker_index.try_emplace(std::this_thread::get_id(), 0);
    if (added) {
      it->second = worker_index.size() - 1;
      try {
        readers[it->second].emplace(ResultStore::open_existing(database, IntegrityCheck::skip));
      } catch (const std::exception&) {
      }
    }
    return it->second;
  };
  boost::asio::thread_pool pool(jobs);  // last, so that it is joined first on the way out
  for (std::size_t k = 0; k < pending.size(); ++k)
    boost::asio::post(pool, [&, k] {
      if (stop) return;
      ++started;
      const std::size_t id = this_worker();
      std::optional<ResultStore>& reader = [&]() -> std::optional<ResultStore>& {
        std::lock_guard lock(workers_mutex);
        return readers[id];
      }();
      bool done_meanwhile = false;
      try {
        done_meanwhile = reader && reader->is_done(pending[k]->key);
      } catch (const std::exception&) {
      }
      Finished f{pending[k], {}, done_meanwhile};
      if (!f.done_elsewhere)
        f.execution = detail::execute(*pending[k], fmt::format("thread {}", id));
      {
        std::lock_guard lock(mutex);
        finished.push_back(std::move(f));
      }
      ready.notify_one();
    });

  std::size_t committed = 0;
  try {
    for (; committed < pending.size(); ++committed) {
      Finished f;
      {
        std::unique_lock lock(mutex);
        ready.wait(lock, [&] { return !finished.empty(); });
        f = std::move(finished.front());
        finished.pop_front();
      }
      const auto* result = f.execution.result ? &*f.execution.result : nullptr;
      if (f.done_elsewhere || !store.commit(*f.cell, result, f.execution.record)) {
        ++summary.done_elsewhere;
      } else if (f.execution.record.done) {
        ++summary.done;
      } else {
        ++summary.failed;
      }
      if (options.log) {
        const std::string state = f.done_elsewhere ? "done by another sweep"
                                  : f.execution.record.done
                                      ? fmt::format("done in {:.2f} s", f.execution.record.wall_s)
                                      : "FAILED: " + f.execution.record.error;
        *options.log << fmt::format(
            "[{}/{}] {} {} ({})\n", summary.already_done + committed + 1, cells.size(),
            detail::describe(*f.cell), state,
            detail::progress_note(std::chrono::duration<double>(Clock::now() - start).count(),
                                  committed + 1, pending.size() - committed - 1));
        options.log->flush();
      }
    }
  } catch (const std::exception& e) {
    stop = true;
    if (options.log) {
      *options.log << fmt::format("sweep stopping: {}; no new cell starts\n", e.what());
      options.log->flush();
    }
    pool.join();  // each worker ends the cell it is running; the tasks left see `stop`
    if (options.log)
      *options.log << fmt::format(
          "sweep stopped: {} committed, {} finished cell(s) not stored, {} cell(s) not started\n",
          committed, started - committed, pending.size() - started);
    throw;
  }
  pool.join();
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace

SweepSummary run_sweep(const Study& study, const std::filesystem::path& database,
                       const SweepOptions& options) {
  const auto start = Clock::now();
  std::vector<std::string> skipped;
  const std::vector<Cell> cells = expand_cells(study, &skipped);
  if (options.log)
    for (const auto& line : skipped) *options.log << line << "\n";
  ResultStore store = ResultStore::open_or_create(database);
  return sweep_cells(study, cells, store, options, start);
}

SweepSummary run_sweep(const Study& study, ResultStore& store, const SweepOptions& options) {
  const auto start = Clock::now();
  std::vector<std::string> skipped;
  const std::vector<Cell> cells = expand_cells(study, &skipped);
  if (options.log)
    for (const auto& line : skipped) *options.log << line << "\n";
  return sweep_cells(study, cells, store, options, start);
}

bool launched_under_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value && std::atoi(value) > 1) return true;
  }
  return false;
}

}  // namespace ssmc::experiments
