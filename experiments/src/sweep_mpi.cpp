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
#include "ssmc/experiments/detail/sweep_ledger.hpp"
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

namespace {

// The study every rank expands: rank 0 reads the file and sends its text, so that all ranks hold
// the same cell list; a failure to read is sent instead, so every rank stops with it.
Study broadcast_study(const std::filesystem::path& study_file, StudyVariant variant, int rank) {
  std::string text, base_dir = study_file.parent_path().string(), error;
  if (rank == 0) {
    try {
      text = read_text(study_file);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  broadcast(error, rank);
  if (!error.empty()) throw std::invalid_argument(error);
  broadcast(text, rank);
  broadcast(base_dir, rank);
  return parse_study(text, study_file.string(), variant, base_dir);
}

// The one message a worker sends per cell: which cell, its run record and its result.
struct FinishedCell {
  std::size_t index = 0;
  RunRecord record;
  std::optional<CellResult> result;
};

nlohmann::json to_json(const FinishedCell& f) {
  const RunRecord& r = f.record;
  return {{"index", f.index},
          {"done", r.done},
          {"error", r.error},
          {"started_at", r.started_at},
          {"finished_at", r.finished_at},
          {"wall_s", r.wall_s},
          {"host", r.host},
          {"worker", r.worker},
          {"result", f.result ? to_json(*f.result) : nlohmann::json(nullptr)}};
}

FinishedCell finished_cell_from_json(const nlohmann::json& m) {
  FinishedCell f;
  f.index = m.at("index").get<std::size_t>();
  f.record = RunRecord{m.at("done").get<bool>(),
                       m.at("error").get<std::string>(),
                       m.at("started_at").get<std::string>(),
                       m.at("finished_at").get<std::string>(),
                       m.at("wall_s").get<double>(),
                       m.at("host").get<std::string>(),
                       m.at("worker").get<std::string>()};
  if (!m.at("result").is_null()) f.result = cell_result_from_json(m.at("result"));
  return f;
}

// Ranks 1..N-1: ask for a cell, run it, send it back, until rank 0 answers -1.
SweepSummary run_remote_worker(const std::vector<Cell>& cells, int rank) {
  SweepSummary summary;
  summary.cells = cells.size();
  send_text("", 0, tag_result);
  const std::string worker = fmt::format("rank {}", rank);
  while (true) {
    long long index = -1;
    check(MPI_Recv(&index, 1, MPI_LONG_LONG, 0, tag_work, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "receive");
    if (index < 0) break;
    const auto k = static_cast<std::size_t>(index);
    detail::Execution e = detail::execute(cells.at(k), worker);
    (e.record.done ? summary.done : summary.failed)++;
    send_text(to_json(FinishedCell{k, e.record, e.result}).dump(), 0, tag_result);
  }
  return summary;
}

// Rank 0: owns the store, hands out the pending cells one at a time to the remote ranks and to its
// own LocalWorker, and commits every result as it arrives (through the ledger the thread runner
// uses too).
class Coordinator {
 public:
  Coordinator(const Study& study, const detail::SweepCells& sweep, ResultStore& store,
              const SweepOptions& options, int ranks)
      : cells_(sweep.cells),
        store_(store),
        ledger_(study, sweep, store, options),
        active_(ranks - 1) {
    ledger_.announce(fmt::format("{} MPI rank(s), rank 0 included", ranks));
  }

  SweepSummary run();

 private:
  long long handle(const std::function<void()>& store_it, bool has_result);
  void on_local(std::pair<std::size_t, detail::Execution>& finished);
  bool poll_remote();

  const std::vector<Cell>& cells_;
  ResultStore& store_;
  detail::SweepLedger ledger_;
  std::size_t next_ = 0, not_stored_ = 0;
  int active_;  // remote workers still to be told to stop
  std::exception_ptr failure_;
  std::optional<LocalWorker> local_;
};

// Every result goes through here: stored unless a commit failed before, then the next cell (or
// -1: stop). A failed commit (disk full, read-only, ...) stops the sweep: every worker gets the
// stop with its next request instead of another cell, and the results still arriving are dropped.
long long Coordinator::handle(const std::function<void()>& store_it, bool has_result) {
  if (failure_) {
    if (has_result) ++not_stored_;
    return -1;
  }
  const std::vector<std::size_t>& pending = ledger_.pending();
  try {
    if (has_result) store_it();
    // Skip cells another sweep finished meanwhile; the root owns the store, so it asks.
    while (next_ < pending.size() && store_.is_done(cells_[pending[next_]].key)) {
      ++next_;
      ledger_.skipped_elsewhere();
    }
    if (next_ < pending.size()) return static_cast<long long>(pending[next_++]);
  } catch (const std::exception& e) {
    failure_ = std::current_exception();
    if (has_result) ++not_stored_;
    ledger_.log_stopping(e, "no worker gets another cell, waiting for those running");
  }
  return -1;
}

void Coordinator::on_local(std::pair<std::size_t, detail::Execution>& finished) {
  auto& [index, e] = finished;
  const long long again = handle([&] { ledger_.commit(cells_.at(index), e); }, true);
  if (again >= 0) local_->start(static_cast<std::size_t>(again));
}

// One remote request, if one is waiting: its result stored, the next cell (or -1) sent back.
bool Coordinator::poll_remote() {
  int flag = 0;
  MPI_Status status;
  check(MPI_Iprobe(MPI_ANY_SOURCE, tag_result, MPI_COMM_WORLD, &flag, &status), "probe");
  if (!flag) return false;
  int from = 0;
  const std::string text = receive_text(from, tag_result);
  const long long index = handle(
      [&] {
        FinishedCell f = finished_cell_from_json(nlohmann::json::parse(text));
        ledger_.commit(cells_.at(f.index), detail::Execution{std::move(f.result), f.record});
      },
      !text.empty());
  check(MPI_Send(&index, 1, MPI_LONG_LONG, from, tag_work, MPI_COMM_WORLD), "send");
  if (index < 0) --active_;
  return true;
}

SweepSummary Coordinator::run() {
  local_.emplace(cells_, "rank 0");
  if (const long long first = handle({}, false); first >= 0)
    local_->start(static_cast<std::size_t>(first));
  // Between polls the coordinator sleeps in the local worker's wait: 2 ms is far below a cell's
  // time and costs no measurable CPU.
  constexpr std::chrono::milliseconds kPoll{2};
  while (active_ > 0 || local_->busy()) {
    bool progress = false;
    if (auto f = local_->finished(std::chrono::milliseconds{0})) {
      on_local(*f);
      progress = true;
    }
    if (active_ > 0 && poll_remote()) progress = true;
    if (progress) continue;
    if (!local_->busy()) {
      std::this_thread::sleep_for(kPoll);
    } else if (auto f = local_->finished(kPoll)) {
      on_local(*f);
    }
  }
  local_.reset();
  if (failure_) {
    ledger_.log_stopped(not_stored_, ledger_.pending().size() - next_);
    std::rethrow_exception(failure_);
  }
  return ledger_.finish();
}

}  // namespace

SweepSummary run_sweep_mpi(const std::filesystem::path& study_file, StudyVariant variant,
                           const std::filesystem::path& database, const SweepOptions& options,
                           bool& is_root) {
  MpiSession mpi;
  is_root = mpi.rank() == 0;
  const Study study = broadcast_study(study_file, variant, mpi.rank());
  // Every rank expands and selects the same cells; only the root logs.
  SweepOptions quiet = options;
  if (!is_root) quiet.log = nullptr;
  const detail::SweepCells sweep = detail::cells_to_sweep(study, quiet);
  if (!is_root) return run_remote_worker(sweep.cells, mpi.rank());
  ResultStore store = ResultStore::open_or_create(database);
  return Coordinator(study, sweep, store, options, mpi.size()).run();
}

#else

bool mpi_available() {
  return false;
}

SweepSummary run_sweep_mpi(const std::filesystem::path&, StudyVariant, const std::filesystem::path&,
                           const SweepOptions&, bool&) {
  throw std::invalid_argument("this ssmc was built without MPI (SSMC_WITH_MPI=OFF)");
}

#endif

}  // namespace ssmc::experiments
