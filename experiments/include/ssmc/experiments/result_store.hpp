#pragma once
// The SQLite result store of sweeps (docs/experiments.md, "Database schema"). One process owns a
// database while it writes; every finished cell is one transaction, so an interrupted sweep loses
// only the cells in flight. WAL journal and a busy timeout let a second sweep or a report share
// the file. A file that is not SQLite, SQLite without our application id and schema version, or
// one of ours that fails SQLite's own consistency check (integrity_check, or quick_check from 64
// MiB on) is refused with a clear error and left byte for byte untouched.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_result.hpp"
#include "ssmc/experiments/sqlite.hpp"
#include "ssmc/experiments/study.hpp"
#include "ssmc/pareto/front.hpp"

namespace ssmc::experiments {

inline constexpr std::int32_t result_store_application_id = 0x53534D43;  // "SSMC"
inline constexpr int result_store_schema_version = 1;

// Thrown for a file that is not one of our result stores (or a newer schema).
class ForeignDatabaseError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// One of ours (or an SQLite file) that SQLite reports as damaged; the message carries SQLite's
// first complaint.
class CorruptDatabaseError : public ForeignDatabaseError {
 public:
  using ForeignDatabaseError::ForeignDatabaseError;
};

// The database, or the folder SQLite keeps its -wal and -shm files in, cannot be read or written:
// "cannot write results.db: read-only file system" (or permission denied, disk full, file too
// large). Never reported as corruption: the file is fine, the place is not.
class StorageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Files larger than this get SQLite's quick_check instead of the full integrity_check when opened
// (quick_check skips the index-content comparison, which is what grows with the file).
inline constexpr std::uintmax_t full_integrity_check_below_bytes = 64u << 20;

enum class IntegrityCheck {
  run,
  skip,  // only for a second connection to a file this process has just checked
};

struct RunRecord {
  bool done = true;  // false: the cell threw; `error` says what
  std::string error;
  std::string started_at;  // UTC, ISO 8601
  std::string finished_at;
  double wall_s = 0.0;
  std::string host;    // host name
  std::string worker;  // "thread 3", "rank 2"
};

struct ExperimentStatus {
  std::string experiment;
  std::int64_t run_count = 0;  // cells of the grid when it was last registered
  std::int64_t done = 0;
  std::int64_t failed = 0;
};

// What the store holds of a finished run (status 'done'), for reports and readers.
struct StoredRun {
  std::string key, parameters_hash, scenario_hash, solver, kind;
  std::uint64_t seed = 0;
  std::map<std::string, double> metrics;
  // The run's front rows in stored order (solver and seed filled in, scenario left empty for the
  // reader to label); empty for kinds without a front.
  std::vector<pareto::FrontPoint> front;
};

struct StoredGridPoint {
  std::string parameters_hash;
  nlohmann::json parameters;  // the scenario overrides of the grid point ({} for none)
};

struct StoredCurve {
  std::string run_key, curve, x_name;
  double x = 0.0, y = 0.0;  // one row per point
};

struct StoredEvaluation {
  std::string run_key;
  std::int64_t episode = 0, step = 0;
  double f1_secrecy_bps_hz = 0.0, f2_energy_j = 0.0;
};

struct StoredTrajectory {
  std::string run_key, csv;
};

// One metric of one run, with the run's identity, options and grid point: the tidy table of every
// run of every experiment (a run without metrics has one row with an empty metric).
struct StoredMetricRow {
  std::string experiment, run_key, solver, kind, name;
  std::int64_t seed = 0;
  std::string status;
  double wall_s = 0.0;
  std::string options_json, parameters_json = "{}";
  std::optional<std::string> metric;
  double value = 0.0;
};

// One table of the store as typed columns (ResultStore::read_table): the Python module's reader
// turns it into a DataFrame with these types, whatever the values, so a column's type never
// depends on its content. NULL reads as NaN in a real column and as no value in a text column.
enum class ColumnType {
  integer,
  unsigned_integer,  // a seed: stored as SQLite's signed 64 bits, read back as the uint64 it was
  real,
  text,
  boolean,
};

struct StoredColumn {
  std::string name;
  ColumnType type = ColumnType::text;
  std::vector<std::int64_t> integers;  // the integer types and boolean (0 or 1)
  std::vector<double> reals;
  std::vector<std::optional<std::string>> texts;
};

struct StoredTable {
  std::string name;
  std::size_t rows = 0;
  std::vector<StoredColumn> columns;
};

// Equality filters of read_table, by column name: a table's own columns and, for the tables of a
// run's results (metrics, evaluations, curves, fronts, trajectories), the run's experiment,
// solver, kind, seed, status and parameters_hash. An integer matches an integer column, a string
// a text one.
using TableFilters = std::map<std::string, std::variant<std::int64_t, std::string>>;

class ResultStore {
 public:
  // For writing. Creates the database when `path` does not exist (atomically: built beside it,
  // then linked into place, so a concurrent opener never sees half a schema); otherwise opens it
  // after the checks above. Either way it then takes and releases the write lock once, so a
  // read-only file, folder or file system is a StorageError here rather than at the first commit.
  static ResultStore open_or_create(const std::filesystem::path& path);
  // For reading (status, reports; writes still work where the place allows them). Refuses a
  // missing file.
  static ResultStore open_existing(const std::filesystem::path& path,
                                   IntegrityCheck check = IntegrityCheck::run);

  // Records (or updates) the experiment's definition and its number of cells.
  void register_experiment(const Study& study, std::size_t run_count);
  std::set<std::string> done_keys(const std::string& experiment);
  bool is_done(const std::string& run_key);
  // One transaction: the run row with its metrics, curves, evaluations, front and trajectory.
  // A run already done (by another sweep on the same file) is left as it is: returns false.
  // A failed run is replaced by a later attempt. A write the place refuses (disk full, read-only)
  // is a StorageError; nothing of the run is kept then.
  bool commit(const Cell& cell, const CellResult* result, const RunRecord& record);
  // Copies the committed runs from the -wal file into the database file and syncs both (SQLite's
  // passive checkpoint: readers are not waited for). A commit alone lives in the -wal file until
  // SQLite's own checkpoint at about 4 MB; a copy of the .db file made before then, or a -wal
  // file lost beside it, loses those runs.
  void checkpoint();
  std::vector<ExperimentStatus> status();

  // Reading an experiment back (every query of the schema lives in result_store.cpp).
  std::string experiment_description(const std::string& experiment);
  std::vector<StoredGridPoint> grid_points(const std::string& experiment);
  // Finished runs with their metrics and front rows, in no particular order.
  std::vector<StoredRun> finished_runs(const std::string& experiment);
  // Points of every curve of finished runs, ordered by run key, curve name and index.
  std::vector<StoredCurve> curves(const std::string& experiment);
  std::vector<StoredEvaluation> evaluations(const std::string& experiment);
  std::vector<StoredTrajectory> trajectories(const std::string& experiment);
  // Every run of every experiment (any status), ordered by experiment, solver, seed, run, metric.
  // `filters` (the runs table's columns) keep only the matching runs.
  std::vector<StoredMetricRow> metric_rows(const TableFilters& filters = {});

  // The tables read_table reads, in schema order: experiments, cells, runs, metrics,
  // evaluations, curves, fronts, trajectories.
  static std::vector<std::string> table_names();
  // The columns a table can be filtered on (read_table's `filters`).
  static std::vector<std::string> filter_names(const std::string& table);
  // Every row of `table` that matches every filter, in a fixed order: experiments and cells by
  // key, runs in the order they were stored, a run's results by run key and index. The fronts'
  // extras (a JSON object of text in the file) become columns: the extras ssmc writes always,
  // as numbers or text as declared in result_store.cpp, then any other extra found, as text.
  // Throws std::invalid_argument for an unknown table or filter.
  StoredTable read_table(const std::string& table, const TableFilters& filters = {});

  detail::Connection& connection() { return db_; }
  const std::filesystem::path& path() const { return db_.path(); }

 private:
  explicit ResultStore(detail::Connection db) : db_(std::move(db)) {}
  void write_experiment(const Study& study, std::size_t run_count);
  bool write_run(const Cell& cell, const CellResult* result, const RunRecord& record);
  detail::Connection db_;
};

// UTC now as "2026-12-13T11:52:07Z".
std::string utc_now();

}  // namespace ssmc::experiments
