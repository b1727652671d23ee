// The MPI runner (Open MPI's C API). Rank 0 owns the database; the other ranks expand the same
// study text into the same cell list, so a cell travels as its index and a result as JSON.
// Rank 0 also runs cells, on a thread of its own that makes no MPI call, so N ranks are N workers.
// Its coordinator polls with MPI_Iprobe and sleeps between polls (a blocking MPI_Probe spins a
// core in Open MPI, which took the core the local worker needs).
#include <fmt/format.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/detail/cell_execution.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/sweep.hpp"

#if SSMC_EXPERIMENTS_WITH_MPI
#include <mpi.h>
#endif

namespace ssmc::experiments {

#if SSMC_EXPERIMENTS_WITH_MPI
namespace {

constexpr int tag_result = 1;  // worker -> root: "" (ready) or a finished cell as JSON
constexpr int tag_work = 2;    // root -> worker: cell index, or -1 to stop

class MpiSession {
 public:
  MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      MPI_Init(nullptr, nullptr);
      owner_ = true;
    }
    // Errors come back as codes (checked below), not as an abort of the whole job.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() {
    if (owner_) MPI_Finalize();
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  bool owner_ = false;
  int rank_ = 0, size_ = 1;
};

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(rc, text, &length);
    throw std::runtime_error(fmt::format("MPI {} failed: {}", what, std::string(text, length)));
  }
}

void broadcast(std::string& text, int rank) {
  long long size = static_cast<long long>(text.size());
  check(MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "broadcast");
  if (rank != 0) text.resize(static_cast<std::size_t>(size));
  check(MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD), "broadcast");
}

void send_text(const std::string& text, int to, int tag) {
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD),
        "send");
}

std::string receive_text(int& from, int tag) {
  MPI_Status status;
  check(MPI_Probe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &status), "probe");
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "receive");
  from = status.MPI_SOURCE;
  return text;
}

// Rank 0's own worker: runs one cell at a time on its thread; the coordinator hands it a cell and
// collects the execution. No MPI call happens on this thread.
class LocalWorker {
 public:
  LocalWorker(const std::vector<Cell>& cells, std::string name)
      : cells_(cells), name_(std::move(name)), thread_([this] { loop(); }) {}
  ~LocalWorker() {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  LocalWorker(const LocalWorker&) = delete;
  LocalWorker& operator=(const LocalWorker&) = delete;

  bool busy() const { return assigned_.has_value(); }
  void start(std::size_t index) {
    {
      std::lock_guard lock(mutex_);
      assigned_ = index;
      todo_ = index;
    }
    wake_.notify_all();
  }
  // The finished cell's index and execution, if it has finished; waits at most `timeout`.
  std::optional<std::pair<std::size_t, detail::Execution>> finished(
      std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!assigned_) return std::nullopt;
    if (!wake_.wait_for(lock, timeout, [&] { return done_.has_value(); })) return std::nullopt;
    auto out = std::make_pair(*assigned_, std::move(*done_));
    done_.reset();
    assigned_.reset();
    return out;
  }

 private:
  void loop() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return quit_ || todo_.has_value(); });
      if (quit_) return;
      const std::size_t index = *todo_;
      todo_.reset();
      lock.unlock();
      detail::Execution e = detail::execute(cells_.at(index), name_);
      lock.lock();
      done_ = std::move(e);
      wake_.notify_all();
    }
  }

  const std::vector<Cell>& cells_;
  const std::string name_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::size_t> assigned_, todo_;  // assigned_ is the coordinator's view
  std::optional<detail::Execution> done_;
  bool quit_ = false;
  std::thread thread_;
};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(fmt::format("{}: cannot read the study file", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

bool mpi_available() {
  return true;
}

SweepSummary run_sweep_mpi(const std::filesystem::path& study_file, bool quick,
                           const std::filesystem::path& database, const SweepOptions& options,
                           bool& is_root) {
  MpiSession mpi;
  is_root = mpi.rank() == 0;
  // Rank 0 reads the file; a failure there is sent as an empty study so every rank stops.
  std::string text, base_dir = study_file.parent_path().string(), error;
  if (is_root) {
    try {
      text = read_text(study_file);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  broadcast(error, mpi.rank());
  if (!error.empty()) throw std::invalid_argument(error);
  broadcast(text, mpi.rank());
  broadcast(base_dir, mpi.rank());
  const Study study = parse_study(text, study_file.string(), quick, base_dir);
  std::vector<std::string> skipped;
  const std::vector<Cell> cells = expand_cells(study, &skipped);
  const auto start = std::chrono::steady_clock::now();
  SweepSummary summary;
  summary.cells = cells.size();

  if (!is_root) {
    send_text("", 0, tag_result);
    const std::string worker = fmt::format("rank {}", mpi.rank());
    while (true) {
      long long index = -1;
      check(MPI_Recv(&index, 1, MPI_LONG_LONG, 0, tag_work, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "receive");
      if (index < 0) break;
      const Cell& cell = cells.at(static_cast<std::size_t>(index));
      detail::Execution e = detail::execute(cell, worker);
      (e.record.done ? summary.done : summary.failed)++;
      nlohmann::json message{{"index", index},
                             {"done", e.record.done},
                             {"error", e.record.error},
                             {"started_at", e.record.started_at},
                             {"finished_at", e.record.finished_at},
                             {"wall_s", e.record.wall_s},
                             {"host", e.record.host},
                             {"worker", e.record.worker},
                             {"result", e.result ? to_json(*e.result) : nlohmann::json(nullptr)}};
      send_text(message.dump(), 0, tag_result);
    }
    return summary;
  }

  if (options.log)
    for (const auto& line : skipped) *options.log << line << "\n";
  ResultStore store = ResultStore::open_or_create(database);
  store.register_experiment(study, cells.size());
  const auto done = store.done_keys(study.experiment());
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (done.count(cells[k].key))
      ++summary.already_done;
    else
      pending.push_back(k);
  }
  if (options.log)
    *options.log << fmt::format(
        "{}: {} cells, {} done before, {} to run on {} MPI rank(s), rank 0 included\n",
        study.experiment(), cells.size(), summary.already_done, pending.size(), mpi.size());

  std::size_t next = 0, committed = 0;
  int active = mpi.size() - 1;  // remote workers still to be told to stop
  std::exception_ptr failure;
  std::size_t not_stored = 0;
  auto store_result = [&](const Cell& cell, const RunRecord& record, const CellResult* result) {
    const bool stored = store.commit(cell, result, record);
    if (!stored)
      ++summary.done_elsewhere;
    else
      (record.done ? summary.done : summary.failed)++;
    ++committed;
    if (options.log) {
      *options.log << fmt::format(
          "[{}/{}] {} {} ({}; {})\n", summary.already_done + committed, cells.size(),
          detail::describe(cell),
          !stored       ? "done by another sweep"
          : record.done ? fmt::format("done in {:.2f} s", record.wall_s)
                        : "FAILED: " + record.error,
          record.worker,
          detail::progress_note(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              committed, pending.size() - committed));
      options.log->flush();
    }
  };
  auto store_message = [&](const std::string& text_in) {
    const auto message = nlohmann::json::parse(text_in);
    const Cell& cell = cells.at(message.at("index").get<std::size_t>());
    RunRecord record{message.at("done").get<bool>(),
                     message.at("error").get<std::string>(),
                     message.at("started_at").get<std::string>(),
                     message.at("finished_at").get<std::string>(),
                     message.at("wall_s").get<double>(),
                     message.at("host").get<std::string>(),
                     message.at("worker").get<std::string>()};
    std::optional<CellResult> result;
    if (!message.at("result").is_null()) result = cell_result_from_json(message.at("result"));
    store_result(cell, record, result ? &*result : nullptr);
  };
  // Every result goes through here: stored unless a commit failed before, then the next cell (or
  // -1: stop). A failed commit (disk full, read-only, ...) stops the sweep: every worker gets the
  // stop with its next request instead of another cell, and the results still arriving are dropped.
  auto handle = [&](const std::function<void()>& store_it, bool has_result) -> long long {
    if (failure) {
      if (has_result) ++not_stored;
      return -1;
    }
    try {
      if (has_result) store_it();
      // Skip cells another sweep finished meanwhile; the root owns the store, so it asks.
      while (next < pending.size() && store.is_done(cells[pending[next]].key)) {
        ++next;
        ++summary.done_elsewhere;
      }
      if (next < pending.size()) return static_cast<long long>(pending[next++]);
    } catch (const std::exception& e) {
      failure = std::current_exception();
      if (has_result) ++not_stored;
      if (options.log) {
        *options.log << fmt::format(
            "sweep stopping: {}; no worker gets another cell, waiting for those running\n",
            e.what());
        options.log->flush();
      }
    }
    return -1;
  };

  std::optional<LocalWorker> local;
  local.emplace(cells, "rank 0");
  auto on_local = [&](std::pair<std::size_t, detail::Execution>& f) {
    auto& [index, e] = f;
    const long long again = handle(
        [&] { store_result(cells.at(index), e.record, e.result ? &*e.result : nullptr); }, true);
    if (again >= 0) local->start(static_cast<std::size_t>(again));
  };
  if (const long long first = handle({}, false); first >= 0)
    local->start(static_cast<std::size_t>(first));
  // Between polls the coordinator sleeps in the local worker's wait: 2 ms is far below a cell's
  // time and costs no measurable CPU.
  constexpr std::chrono::milliseconds kPoll{2};
  while (active > 0 || local->busy()) {
    bool progress = false;
    if (auto f = local->finished(std::chrono::milliseconds{0})) {
      on_local(*f);
      progress = true;
    }
    if (active > 0) {
      int flag = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, tag_result, MPI_COMM_WORLD, &flag, &status), "probe");
      if (flag) {
        int from = 0;
        const std::string text_in = receive_text(from, tag_result);
        const long long index = handle([&] { store_message(text_in); }, !text_in.empty());
        check(MPI_Send(&index, 1, MPI_LONG_LONG, from, tag_work, MPI_COMM_WORLD), "send");
        if (index < 0) --active;
        progress = true;
      }
    }
    if (progress) continue;
    if (!local->busy()) {
      std::this_thread::sleep_for(kPoll);
    } else if (auto f = local->finished(kPoll)) {
      on_local(*f);
    }
  }
  local.reset();
  if (failure) {
    if (options.log)
      *options.log << fmt::format(
          "sweep stopped: {} committed, {} finished cell(s) not stored, {} cell(s) not started\n",
          committed, not_stored, pending.size() - next);
    std::rethrow_exception(failure);
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

#else

bool mpi_available() {
  return false;
}

SweepSummary run_sweep_mpi(const std::filesystem::path&, bool, const std::filesystem::path&,
                           const SweepOptions&, bool&) {
  throw std::invalid_argument("this ssmc was built without MPI (SSMC_WITH_MPI=OFF)");
}

#endif

}  // namespace ssmc::experiments
