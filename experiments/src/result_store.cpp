#include "ssmc/experiments/result_store.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <fstream>
#include <limits>
#include <system_error>
#include <vector>

namespace ssmc::experiments {
namespace {

namespace fs = std::filesystem;
using detail::Connection;

constexpr const char* schema_sql = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE experiments(
  experiment TEXT PRIMARY KEY, study TEXT NOT NULL, variant TEXT NOT NULL, description TEXT,
  definition TEXT NOT NULL, run_count INTEGER NOT NULL, registered_at TEXT NOT NULL);
CREATE TABLE cells(
  experiment TEXT NOT NULL, parameters_hash TEXT NOT NULL, parameters TEXT NOT NULL,
  scenario_hash TEXT NOT NULL, scenario TEXT NOT NULL,
  PRIMARY KEY(experiment, parameters_hash));
CREATE TABLE runs(
  run_key TEXT PRIMARY KEY, experiment TEXT NOT NULL, parameters_hash TEXT NOT NULL,
  solver TEXT NOT NULL, kind TEXT NOT NULL, name TEXT NOT NULL, options TEXT NOT NULL,
  seed INTEGER NOT NULL, scenario_hash TEXT NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('done', 'failed')), error TEXT,
  started_at TEXT, finished_at TEXT, wall_s REAL, host TEXT, worker TEXT,
  UNIQUE(experiment, parameters_hash, solver, seed));
CREATE INDEX runs_by_experiment ON runs(experiment, status);
CREATE TABLE metrics(run_key TEXT NOT NULL, name TEXT NOT NULL, value REAL,
  PRIMARY KEY(run_key, name));
CREATE TABLE evaluations(run_key TEXT NOT NULL, idx INTEGER NOT NULL, episode INTEGER NOT NULL,
  step INTEGER NOT NULL, f1_secrecy_bps_hz REAL, f2_energy_j REAL, PRIMARY KEY(run_key, idx));
CREATE TABLE curves(run_key TEXT NOT NULL, curve TEXT NOT NULL, x_name TEXT NOT NULL,
  idx INTEGER NOT NULL, x REAL, y REAL, PRIMARY KEY(run_key, curve, idx));
CREATE TABLE fronts(run_key TEXT NOT NULL, idx INTEGER NOT NULL, f1_secrecy_bps_hz REAL,
  f2_energy_j REAL, feasible INTEGER NOT NULL, weight REAL, extras TEXT NOT NULL,
  PRIMARY KEY(run_key, idx));
CREATE TABLE trajectories(run_key TEXT PRIMARY KEY, csv TEXT NOT NULL);
)sql";

constexpr std::array<const char*, 6> child_tables{"metrics", "evaluations",  "curves",
                                                  "fronts",  "trajectories", "runs"};

void configure(Connection& db) {
  sqlite3_busy_timeout(db.handle(), 120000);
  db.execute("PRAGMA synchronous = NORMAL");
}

// What a failed call says about the place the file lives in, when it is the place that failed
// (SQLite reports a full disk as SQLITE_FULL without an errno, a read-only file system as EROFS
// under several codes); empty for anything else.
std::string storage_failure(const detail::SqliteError& e) {
  switch (e.system_errno()) {
    case EROFS:
      return "read-only file system";
    case EACCES:
    case EPERM:
      return "permission denied";
    case ENOSPC:
    case EDQUOT:
      return "disk full";
    case EFBIG:
      return "file too large (the file size limit is reached)";
    default:
      break;
  }
  switch (e.code() & 0xff) {
    case SQLITE_FULL:
      return "disk full";
    case SQLITE_READONLY:
      return "read-only database";
    case SQLITE_PERM:
      return "permission denied";
    case SQLITE_CANTOPEN:
      return e.system_errno() ? std::generic_category().message(e.system_errno())
                              : "cannot open the file";
    case SQLITE_IOERR:
      return e.system_errno()
                 ? "input/output error: " + std::generic_category().message(e.system_errno())
                 : "input/output error";
    default:
      return {};
  }
}

bool is_corruption(const detail::SqliteError& e) {
  const int primary = e.code() & 0xff;
  return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB;
}

std::string access_failure(int error) {
  switch (error) {
    case EROFS:
      return "read-only file system";
    case EACCES:
    case EPERM:
      return "permission denied";
    default:
      return std::generic_category().message(error);
  }
}

// The database file, or the folder SQLite creates the -wal and -shm files in, that this process
// may not write, as "cannot write PLACE: read-only file system"; empty when both are writable.
// Asked of the file system itself because the errno SQLite keeps after a failed open is that of
// its last attempt, typically ENOENT of a read-only retry.
std::string unwritable(const fs::path& path, std::string_view verb) {
  std::error_code ec;
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    return fmt::format("cannot {} {}: {}", verb, path.string(), access_failure(errno));
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (::access(folder.c_str(), W_OK) != 0) {
    const std::string reason = access_failure(errno);
    if (verb == "create") return fmt::format("cannot create {}: {}", path.string(), reason);
    return fmt::format(
        "cannot write {} (the folder of {}, where SQLite keeps its -wal and -shm "
        "files): {}",
        folder.string(), path.filename().string(), reason);
  }
  return {};
}

// Rethrows a storage failure as StorageError ("cannot write PATH: disk full (SQLite's words)") and
// corruption as CorruptDatabaseError; anything else as it is.
[[noreturn]] void rethrow_classified(const detail::SqliteError& e, const fs::path& path,
                                     std::string_view verb) {
  if (is_corruption(e))
    throw CorruptDatabaseError(fmt::format("{}: corrupt SQLite database ({}); refusing to touch it",
                                           path.string(), e.what()));
  const int primary = e.code() & 0xff;
  if (primary == SQLITE_CANTOPEN || primary == SQLITE_READONLY || primary == SQLITE_PERM ||
      primary == SQLITE_IOERR) {
    const std::string place = unwritable(path, verb == "read" ? "write" : verb);
    if (!place.empty()) throw StorageError(fmt::format("{} ({})", place, e.what()));
  }
  const std::string failure = storage_failure(e);
  if (!failure.empty())
    throw StorageError(
        fmt::format("cannot {} {}: {} ({})", verb, path.string(), failure, e.what()));
  throw e;
}

template <class F>
auto classified(const fs::path& path, std::string_view verb, F&& f) {
  try {
    return f();
  } catch (const detail::SqliteError& e) {
    rethrow_classified(e, path, verb);
  }
}

// SQLite's first complaint: integrity_check prefixes its first row with "*** in database main
// ***" and a line break, and puts further complaints on further lines of the same row.
std::string first_complaint(std::string text) {
  constexpr std::string_view prefix = "*** in database main ***\n";
  if (text.starts_with(prefix)) text.erase(0, prefix.size());
  const auto end = text.find_first_of("\r\n");
  if (end != std::string::npos) text.erase(end);
  return text;
}

// A read-only connection to a WAL database creates its -wal and -shm files when they are missing,
// and cannot remove them when it closes. A corrupt file gets them removed again, so the folder is
// as it was. (Not another program's database: it may have opened the file meanwhile and be using
// them.)
class SidecarFiles {
 public:
  explicit SidecarFiles(const fs::path& path) {
    for (const char* suffix : {"-wal", "-shm"}) {
      const fs::path file = path.string() + suffix;
      std::error_code ec;
      if (!fs::exists(file, ec)) new_.push_back(file);
    }
  }
  // Only while the -wal file is empty: one with content belongs to a writer.
  void remove_new() const {
    std::error_code ec;
    for (const fs::path& file : new_)
      if (file.string().ends_with("-wal") && fs::exists(file, ec) && fs::file_size(file, ec) != 0)
        return;
    for (const fs::path& file : new_) fs::remove(file, ec);
  }

 private:
  std::vector<fs::path> new_;
};

void check_integrity(Connection& db, const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  const bool small = !ec && size < full_integrity_check_below_bytes;
  const char* pragma = small ? "integrity_check" : "quick_check";
  auto check = db.prepare(fmt::format("PRAGMA {}", pragma));
  const std::string verdict = check.step() ? check.text(0) : "no answer";
  if (verdict != "ok")
    throw CorruptDatabaseError(
        fmt::format("{}: corrupt SQLite database ({}: {}); refusing to touch it", path.string(),
                    pragma, first_complaint(verdict)));
}

void read_checks(const fs::path& path, IntegrityCheck integrity);
void read_checks_classified(const fs::path& path, IntegrityCheck integrity);

// The checks that refuse a foreign or damaged file, on a read-only connection so nothing is
// written.
void check_ours(const fs::path& path, IntegrityCheck integrity) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw ForeignDatabaseError(fmt::format("{}: not a regular file", path.string()));
  std::array<char, 16> header{};
  // A file this process already has open through SQLite passed this check when it was opened,
  // and reading it here would drop SQLite's locks on it (detail::process_has_connection).
  if (!detail::process_has_connection(path)) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw StorageError(
          fmt::format("cannot read {}: {}", path.string(), std::generic_category().message(errno)));
    in.read(header.data(), header.size());
    if (in.gcount() != 16 ||
        std::string_view(header.data(), 16) != std::string_view("SQLite format 3\0", 16))
      throw ForeignDatabaseError(fmt::format(
          "{}: not an SQLite database (no 'SQLite format 3' header); refusing to touch it",
          path.string()));
  }
  const SidecarFiles sidecars(path);
  try {
    read_checks(path, integrity);
  } catch (const CorruptDatabaseError&) {
    sidecars.remove_new();  // the connection is closed by now
    throw;
  }
}

void read_checks(const fs::path& path, IntegrityCheck integrity) {
  try {
    read_checks_classified(path, integrity);
  } catch (const detail::SqliteError& e) {  // neither corrupt nor the place: not our schema
    throw ForeignDatabaseError(fmt::format(
        "{}: an SQLite database, but not a readable ssmc result store ({}); refusing to touch it",
        path.string(), e.what()));
  }
}

void read_checks_classified(const fs::path& path, IntegrityCheck integrity) {
  classified(path, "read", [&] {
    Connection db(path, SQLITE_OPEN_READONLY);
    sqlite3_busy_timeout(db.handle(), 120000);
    auto app = db.prepare("PRAGMA application_id");
    app.step();
    const auto application_id = app.integer(0);
    if (application_id != result_store_application_id)
      throw ForeignDatabaseError(fmt::format(
          "{}: an SQLite database, but not an ssmc result store (application_id {:#x}, expected "
          "{:#x}); refusing to touch it",
          path.string(), application_id, result_store_application_id));
    if (integrity == IntegrityCheck::run) check_integrity(db, path);
    auto version = db.prepare("SELECT value FROM meta WHERE key = 'schema_version'");
    if (!version.step())
      throw ForeignDatabaseError(
          fmt::format("{}: an ssmc application id without a schema version; refusing to touch it",
                      path.string()));
    if (version.text(0) != std::to_string(result_store_schema_version))
      throw ForeignDatabaseError(
          fmt::format("{}: ssmc result store of schema version {}, this ssmc reads version {}",
                      path.string(), version.text(0), result_store_schema_version));
  });
}

Connection open_checked(const fs::path& path, IntegrityCheck integrity) {
  check_ours(path, integrity);
  return classified(path, "open", [&] {
    Connection db(path, SQLITE_OPEN_READWRITE);
    configure(db);
    auto mode = db.prepare("PRAGMA journal_mode = WAL");
    mode.step();
    return db;
  });
}

// SQLite opens a write-protected file read-only without a word, and a folder it cannot create the
// -wal file in fails only at the first write: take the write lock once to find out now.
void check_writable(Connection& db) {
  if (sqlite3_db_readonly(db.handle(), "main") == 1) {
    const std::string place = unwritable(db.path(), "write");
    throw StorageError(place.empty() ? fmt::format("cannot write {}: SQLite opened it read-only",
                                                   db.path().string())
                                     : place);
  }
  classified(db.path(), "write", [&] {
    db.execute("BEGIN IMMEDIATE");
    db.execute("ROLLBACK");
  });
}

void create_at(const fs::path& path) {
  const fs::path tmp = path.string() + fmt::format(".creating.{}", ::getpid());
  std::error_code ec;
  fs::remove(tmp, ec);
  try {
    Connection db(tmp, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    configure(db);
    db.execute(fmt::format("PRAGMA application_id = {}", result_store_application_id));
    db.execute(fmt::format("PRAGMA user_version = {}", result_store_schema_version));
    detail::Transaction tx(db);
    db.execute(schema_sql);
    db.execute(
        fmt::format("INSERT INTO meta VALUES ('format', 'ssmc-results'), ('schema_version', '{}'), "
                    "('created_at', '{}')",
                    result_store_schema_version, utc_now()));
    tx.commit();
    auto mode = db.prepare("PRAGMA journal_mode = WAL");  // persists in the file header
    mode.step();
  } catch (const detail::SqliteError& e) {
    fs::remove(tmp, ec);
    for (const char* suffix : {"-wal", "-shm", "-journal"}) fs::remove(tmp.string() + suffix, ec);
    rethrow_classified(e, path, "create");
  }
  // link() fails when the target exists, so a database created meanwhile by another sweep wins.
  const int rc = ::link(tmp.c_str(), path.c_str());
  const int link_errno = errno;
  fs::remove(tmp, ec);
  if (rc != 0 && link_errno != EEXIST)
    throw StorageError(fmt::format("cannot create {}: {}", path.string(),
                                   std::generic_category().message(link_errno)));
}

}  // namespace

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::array<char, 32> buffer{};
  std::strftime(buffer.data(), buffer.size(), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer.data();
}

ResultStore ResultStore::open_or_create(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) create_at(path);
  Connection db = open_checked(path, IntegrityCheck::run);
  check_writable(db);
  return ResultStore(std::move(db));
}

ResultStore ResultStore::open_existing(const fs::path& path, IntegrityCheck check) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw std::invalid_argument(fmt::format("{}: no such result database", path.string()));
  return ResultStore(open_checked(path, check));
}

void ResultStore::register_experiment(const Study& study, std::size_t run_count) {
  classified(path(), "write", [&] { write_experiment(study, run_count); });
}

void ResultStore::write_experiment(const Study& study, std::size_t run_count) {
  detail::Transaction tx(db_);
  auto st = db_.prepare(
      "INSERT INTO experiments VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7) ON CONFLICT(experiment) DO "
      "UPDATE SET description = ?4, definition = ?5, run_count = ?6, registered_at = ?7");
  st.bind(1, study.experiment())
      .bind(2, study.name)
      .bind(3, variant_name(study.variant))
      .bind(4, study.description)
      .bind(5, study.source_text)
      .bind(6, static_cast<std::int64_t>(run_count))
      .bind(7, utc_now());
  st.run();
  tx.commit();
}

std::set<std::string> ResultStore::done_keys(const std::string& experiment) {
  auto st = db_.prepare("SELECT run_key FROM runs WHERE experiment = ?1 AND status = 'done'");
  st.bind(1, experiment);
  std::set<std::string> keys;
  while (st.step()) keys.insert(st.text(0));
  return keys;
}

bool ResultStore::is_done(const std::string& run_key) {
  auto st = db_.prepare("SELECT 1 FROM runs WHERE run_key = ?1 AND status = 'done'");
  st.bind(1, run_key);
  return st.step();
}

bool ResultStore::commit(const Cell& cell, const CellResult* result, const RunRecord& record) {
  return classified(path(), "write", [&] { return write_run(cell, result, record); });
}

void ResultStore::checkpoint() {
  classified(path(), "write", [&] {
    auto st = db_.prepare("PRAGMA wal_checkpoint(PASSIVE)");
    st.step();
  });
}

bool ResultStore::write_run(const Cell& cell, const CellResult* result, const RunRecord& record) {
  detail::Transaction tx(db_);
  if (is_done(cell.key)) return false;
  for (const char* table : child_tables) {
    auto del = db_.prepare(fmt::format("DELETE FROM {} WHERE run_key = ?1", table));
    del.bind(1, cell.key);
    del.run();
  }
  {
    auto st = db_.prepare("INSERT OR IGNORE INTO cells VALUES (?1, ?2, ?3, ?4, ?5)");
    st.bind(1, cell.experiment)
        .bind(2, cell.parameters_hash)
        .bind(3, cell.parameters.dump())
        .bind(4, cell.scenario_hash)
        .bind(5, to_toml(cell.scenario, false));
    st.run();
  }
  {
    auto st = db_.prepare(
        "INSERT INTO runs VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, "
        "?15, ?16)");
    st.bind(1, cell.key)
        .bind(2, cell.experiment)
        .bind(3, cell.parameters_hash)
        .bind(4, cell.solver)
        .bind(5, cell.kind)
        .bind(6, cell.name)
        .bind(7, cell.options.dump())
        .bind(8, static_cast<std::int64_t>(cell.seed))
        .bind(9, cell.scenario_hash)
        .bind(10, std::string_view(record.done ? "done" : "failed"));
    if (record.error.empty())
      st.bind_null(11);
    else
      st.bind(11, record.error);
    st.bind(12, record.started_at)
        .bind(13, record.finished_at)
        .bind(14, record.wall_s)
        .bind(15, record.host)
        .bind(16, record.worker);
    st.run();
  }
  if (result) {
    auto metric = db_.prepare("INSERT INTO metrics VALUES (?1, ?2, ?3)");
    for (const auto& [name, value] : result->metrics) {
      metric.bind(1, cell.key).bind(2, name).bind(3, value);
      metric.run();
    }
    auto evaluation = db_.prepare("INSERT INTO evaluations VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (std::size_t k = 0; k < result->evaluations.size(); ++k) {
      const auto& e = result->evaluations[k];
      evaluation.bind(1, cell.key)
          .bind(2, static_cast<std::int64_t>(k))
          .bind(3, e.episode)
          .bind(4, e.step)
          .bind(5, e.f1_secrecy_bps_hz)
          .bind(6, e.f2_energy_j);
      evaluation.run();
    }
    auto curve = db_.prepare("INSERT INTO curves VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (const auto& c : result->curves)
      for (std::size_t k = 0; k < c.y.size(); ++k) {
        curve.bind(1, cell.key)
            .bind(2, c.name)
            .bind(3, c.x_name)
            .bind(4, static_cast<std::int64_t>(k))
            .bind(5, c.x.at(k))
            .bind(6, c.y[k]);
        curve.run();
      }
    if (result->front) {
      auto point = db_.prepare("INSERT INTO fronts VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
      for (std::size_t k = 0; k < result->front->points.size(); ++k) {
        const auto& p = result->front->points[k];
        nlohmann::json extras = nlohmann::json::object();
        for (const auto& [key, value] : p.extras) extras[key] = value;
        point.bind(1, cell.key)
            .bind(2, static_cast<std::int64_t>(k))
            .bind(3, p.objectives.at(0))
            .bind(4, p.objectives.at(1))
            .bind(5, static_cast<std::int64_t>(p.feasible))
            .bind(6, p.weight)
            .bind(7, extras.dump());
        point.run();
      }
    }
    if (!result->trajectory_csv.empty()) {
      auto st = db_.prepare("INSERT INTO trajectories VALUES (?1, ?2)");
      st.bind(1, cell.key).bind(2, result->trajectory_csv);
      st.run();
    }
  }
  tx.commit();
  return true;
}

std::vector<ExperimentStatus> ResultStore::status() {
  auto st = db_.prepare(
      "SELECT e.experiment, e.run_count, "
      "(SELECT COUNT(*) FROM runs r WHERE r.experiment = e.experiment AND r.status = 'done'), "
      "(SELECT COUNT(*) FROM runs r WHERE r.experiment = e.experiment AND r.status = 'failed') "
      "FROM experiments e ORDER BY e.experiment");
  std::vector<ExperimentStatus> out;
  while (st.step()) out.push_back({st.text(0), st.integer(1), st.integer(2), st.integer(3)});
  return out;
}

std::string ResultStore::experiment_description(const std::string& experiment) {
  auto st = db_.prepare("SELECT description FROM experiments WHERE experiment = ?1");
  st.bind(1, experiment);
  return st.step() ? st.text(0) : std::string();
}

std::vector<StoredGridPoint> ResultStore::grid_points(const std::string& experiment) {
  auto st = db_.prepare("SELECT parameters_hash, parameters FROM cells WHERE experiment = ?1");
  st.bind(1, experiment);
  std::vector<StoredGridPoint> out;
  while (st.step()) out.push_back({st.text(0), nlohmann::json::parse(st.text(1))});
  return out;
}

std::vector<StoredRun> ResultStore::finished_runs(const std::string& experiment) {
  std::vector<StoredRun> runs;
  std::map<std::string, std::size_t> index;
  {
    auto st = db_.prepare(
        "SELECT run_key, parameters_hash, solver, kind, seed, scenario_hash FROM runs WHERE "
        "experiment = ?1 AND status = 'done'");
    st.bind(1, experiment);
    while (st.step()) {
      StoredRun r;
      r.key = st.text(0);
      r.parameters_hash = st.text(1);
      r.solver = st.text(2);
      r.kind = st.text(3);
      r.seed = static_cast<std::uint64_t>(st.integer(4));
      r.scenario_hash = st.text(5);
      index[r.key] = runs.size();
      runs.push_back(std::move(r));
    }
  }
  {
    auto st = db_.prepare(
        "SELECT m.run_key, m.name, m.value FROM metrics m JOIN runs r USING (run_key) WHERE "
        "r.experiment = ?1 AND r.status = 'done'");
    st.bind(1, experiment);
    while (st.step()) runs[index.at(st.text(0))].metrics[st.text(1)] = st.real(2);
  }
  auto st = db_.prepare(
      "SELECT f.run_key, f.f1_secrecy_bps_hz, f.f2_energy_j, f.feasible, f.weight, f.extras "
      "FROM fronts f JOIN runs r USING (run_key) WHERE r.experiment = ?1 AND r.status = "
      "'done' ORDER BY f.run_key, f.idx");
  st.bind(1, experiment);
  while (st.step()) {
    StoredRun& r = runs[index.at(st.text(0))];
    pareto::FrontPoint p;
    p.solver = r.solver;
    p.seed = r.seed;
    p.objectives = {st.real(1), st.real(2)};
    p.feasible = st.integer(3) != 0;
    p.weight = st.real(4);
    const auto extras = nlohmann::json::parse(st.text(5));
    for (auto it = extras.begin(); it != extras.end(); ++it)
      p.extras.emplace_back(it.key(), it->get<std::string>());
    r.front.push_back(std::move(p));
  }
  return runs;
}

std::vector<StoredCurve> ResultStore::curves(const std::string& experiment) {
  auto st = db_.prepare(
      "SELECT c.run_key, c.curve, c.x_name, c.x, c.y FROM curves c JOIN runs r USING "
      "(run_key) WHERE r.experiment = ?1 AND r.status = 'done' ORDER BY c.run_key, c.curve, "
      "c.idx");
  st.bind(1, experiment);
  std::vector<StoredCurve> out;
  while (st.step()) out.push_back({st.text(0), st.text(1), st.text(2), st.real(3), st.real(4)});
  return out;
}

std::vector<StoredEvaluation> ResultStore::evaluations(const std::string& experiment) {
  auto st = db_.prepare(
      "SELECT e.run_key, e.episode, e.step, e.f1_secrecy_bps_hz, e.f2_energy_j FROM "
      "evaluations e JOIN runs r USING (run_key) WHERE r.experiment = ?1 AND r.status = "
      "'done' ORDER BY e.run_key, e.idx");
  st.bind(1, experiment);
  std::vector<StoredEvaluation> out;
  while (st.step())
    out.push_back({st.text(0), st.integer(1), st.integer(2), st.real(3), st.real(4)});
  return out;
}

std::vector<StoredTrajectory> ResultStore::trajectories(const std::string& experiment) {
  auto st = db_.prepare(
      "SELECT t.run_key, t.csv FROM trajectories t JOIN runs r USING (run_key) WHERE "
      "r.experiment = ?1 AND r.status = 'done'");
  st.bind(1, experiment);
  std::vector<StoredTrajectory> out;
  while (st.step()) out.push_back({st.text(0), st.text(1)});
  return out;
}

namespace {

struct ColumnSpec {
  const char* name;
  ColumnType type;
};

struct TableSpec {
  const char* name;
  std::vector<ColumnSpec> columns;  // as read, in schema order
  const char* order;
  bool of_run;  // the rows of runs' results: also filtered by the run's columns (through runs)
};

constexpr ColumnType integer = ColumnType::integer, seed_type = ColumnType::unsigned_integer,
                     real = ColumnType::real, text = ColumnType::text,
                     boolean = ColumnType::boolean;

const std::vector<TableSpec>& table_specs() {
  static const std::vector<TableSpec> specs{
      {"experiments",
       {{"experiment", text},
        {"study", text},
        {"variant", text},
        {"description", text},
        {"definition", text},
        {"run_count", integer},
        {"registered_at", text}},
       "t.experiment",
       false},
      {"cells",
       {{"experiment", text},
        {"parameters_hash", text},
        {"parameters", text},
        {"scenario_hash", text},
        {"scenario", text}},
       "t.experiment, t.parameters_hash",
       false},
      // In the order the runs were stored (a rerun of a failed run is stored anew).
      {"runs",
       {{"run_key", text},
        {"experiment", text},
        {"parameters_hash", text},
        {"solver", text},
        {"kind", text},
        {"name", text},
        {"options", text},
        {"seed", seed_type},
        {"scenario_hash", text},
        {"status", text},
        {"error", text},
        {"started_at", text},
        {"finished_at", text},
        {"wall_s", real},
        {"host", text},
        {"worker", text}},
       "t.rowid",
       false},
      {"metrics", {{"run_key", text}, {"name", text}, {"value", real}}, "t.run_key, t.name", true},
      {"evaluations",
       {{"run_key", text},
        {"idx", integer},
        {"episode", integer},
        {"step", integer},
        {"f1_secrecy_bps_hz", real},
        {"f2_energy_j", real}},
       "t.run_key, t.idx",
       true},
      {"curves",
       {{"run_key", text},
        {"curve", text},
        {"x_name", text},
        {"idx", integer},
        {"x", real},
        {"y", real}},
       "t.run_key, t.curve, t.idx",
       true},
      {"fronts",
       {{"run_key", text},
        {"idx", integer},
        {"f1_secrecy_bps_hz", real},
        {"f2_energy_j", real},
        {"feasible", boolean},
        {"weight", real},
        {"extras", text}},
       "t.run_key, t.idx",
       true},
      {"trajectories", {{"run_key", text}, {"csv", text}}, "t.run_key", true},
  };
  return specs;
}

// The run's columns that the tables of its results are filtered on, and every column of runs
// that the results table (metric_rows) is.
const std::vector<ColumnSpec> run_filters{{"experiment", text}, {"solver", text},
                                          {"kind", text},       {"seed", seed_type},
                                          {"status", text},     {"parameters_hash", text}};

// The extras that ssmc writes into a front row (ssmc::played_front_point, lib/played_point.hpp, the
// offline modes), with their types; read_table gives each its column even where no row has it.
const std::vector<ColumnSpec> front_extras{{"violation_share", real},
                                           {"hard_violation_slots", real},
                                           {"slots", real},
                                           {"episodes", real},
                                           {"mode", text},
                                           {"label", text},
                                           {"status", text},
                                           {"outcome", text},
                                           {"iterations", real},
                                           {"evaluations", real},
                                           {"seconds", real},
                                           {"violation", real},
                                           {"decision", text}};

const TableSpec& table_spec(const std::string& table) {
  for (const auto& spec : table_specs())
    if (table == spec.name) return spec;
  std::string known;
  for (const auto& spec : table_specs())
    known += (known.empty() ? "" : ", ") + std::string(spec.name);
  throw std::invalid_argument(
      fmt::format("unknown table '{}' of the result store (tables: {})", table, known));
}

const ColumnSpec* find_column(const std::vector<ColumnSpec>& columns, const std::string& name) {
  for (const auto& c : columns)
    if (name == c.name) return &c;
  return nullptr;
}

using AllowedColumns = std::vector<std::pair<const char*, const std::vector<ColumnSpec>*>>;

std::vector<std::string> names_of(const AllowedColumns& allowed) {
  std::vector<std::string> names;
  for (const auto& [alias, columns] : allowed)
    for (const auto& c : *columns)
      if (std::find(names.begin(), names.end(), c.name) == names.end()) names.push_back(c.name);
  return names;
}

// What a table is filtered on: its own columns, then (for a run's results) the run's.
AllowedColumns allowed_filters(const TableSpec& spec) {
  AllowedColumns allowed{{"t", &spec.columns}};
  if (spec.of_run) allowed.push_back({"r", &run_filters});
  return allowed;
}

bool is_integer(ColumnType type) {
  return type != ColumnType::real && type != ColumnType::text;
}

// " AND alias.column = ?k" for each filter, checked against the columns it may name; the values
// are bound by bind_filters in the same order.
std::string where_clause(const std::string& table, const TableFilters& filters,
                         const AllowedColumns& allowed) {
  std::string sql;
  int index = 1;
  for (const auto& [name, value] : filters) {
    const ColumnSpec* column = nullptr;
    const char* alias = nullptr;
    for (const auto& [a, columns] : allowed)
      if ((column = find_column(*columns, name))) {
        alias = a;
        break;
      }
    if (!column) {
      std::string known;
      for (const auto& name_of : names_of(allowed)) known += (known.empty() ? "" : ", ") + name_of;
      throw std::invalid_argument(
          fmt::format("no filter '{}' on the {} table (filters: {})", name, table, known));
    }
    const bool integer_value = std::holds_alternative<std::int64_t>(value);
    if (integer_value != is_integer(column->type))
      throw std::invalid_argument(
          fmt::format("filter '{}' on the {} table: expected {}", name, table,
                      is_integer(column->type) ? "an integer" : "a string"));
    sql += fmt::format(" AND {}.{} = ?{}", alias, column->name, index++);
  }
  return sql;
}

void bind_filters(detail::Statement& st, const TableFilters& filters) {
  int index = 1;
  for (const auto& [name, value] : filters) {
    if (const auto* i = std::get_if<std::int64_t>(&value))
      st.bind(index++, *i);
    else
      st.bind(index++, std::string_view(std::get<std::string>(value)));
  }
}

}  // namespace

std::vector<StoredMetricRow> ResultStore::metric_rows(const TableFilters& filters) {
  const auto& runs = table_spec("runs").columns;
  auto st = db_.prepare(
      "SELECT r.experiment, r.run_key, r.solver, r.kind, r.name, r.seed, r.status, r.wall_s, "
      "r.options, c.parameters, m.name, m.value FROM runs r LEFT JOIN cells c ON c.experiment = "
      "r.experiment AND c.parameters_hash = r.parameters_hash LEFT JOIN metrics m ON m.run_key = "
      "r.run_key WHERE 1" +
      where_clause("results", filters, {{"r", &runs}}) +
      " ORDER BY r.experiment, r.solver, r.seed, r.run_key, m.name");
  bind_filters(st, filters);
  std::vector<StoredMetricRow> out;
  while (st.step()) {
    StoredMetricRow row;
    row.experiment = st.text(0);
    row.run_key = st.text(1);
    row.solver = st.text(2);
    row.kind = st.text(3);
    row.name = st.text(4);
    row.seed = st.integer(5);
    row.status = st.text(6);
    row.wall_s = st.real(7);
    row.options_json = st.text(8);
    if (!st.is_null(9)) row.parameters_json = st.text(9);
    if (!st.is_null(10)) row.metric = st.text(10);
    row.value = st.real(11);
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::string> ResultStore::table_names() {
  std::vector<std::string> names;
  for (const auto& spec : table_specs()) names.push_back(spec.name);
  return names;
}

std::vector<std::string> ResultStore::filter_names(const std::string& table) {
  if (table == "results") return names_of({{"r", &table_spec("runs").columns}});
  return names_of(allowed_filters(table_spec(table)));
}

namespace {

double extra_number(const std::string& key, const std::string& value) {
  if (value.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::size_t used = 0;
  double number = 0.0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size())
    throw std::invalid_argument(
        fmt::format("front extra '{}' holds '{}', not a number", key, value));
  return number;
}

// The fronts' extras column (a JSON object of text per row) as one column per extra: the
// declared ones in their order and type, then any other, by name, as text.
void expand_front_extras(StoredTable& table) {
  auto at = std::find_if(table.columns.begin(), table.columns.end(),
                         [](const StoredColumn& c) { return c.name == "extras"; });
  std::vector<nlohmann::json> rows;
  rows.reserve(table.rows);
  std::set<std::string> others;
  for (const auto& extras : at->texts) {
    rows.push_back(nlohmann::json::parse(extras.value_or("{}")));
    for (auto it = rows.back().begin(); it != rows.back().end(); ++it)
      if (!find_column(front_extras, it.key())) others.insert(it.key());
  }
  std::vector<ColumnSpec> specs = front_extras;
  for (const auto& name : others) specs.push_back({name.c_str(), text});
  std::vector<StoredColumn> columns;
  for (const auto& spec : specs) {
    StoredColumn c{spec.name, spec.type, {}, {}, {}};
    for (const auto& row : rows) {
      const auto it = row.find(spec.name);
      const std::optional<std::string> value =
          it == row.end() ? std::nullopt : std::optional(it->get<std::string>());
      if (spec.type == real)
        c.reals.push_back(value ? extra_number(spec.name, *value)
                                : std::numeric_limits<double>::quiet_NaN());
      else
        c.texts.push_back(value);
    }
    columns.push_back(std::move(c));
  }
  at = table.columns.erase(at);
  table.columns.insert(at, std::make_move_iterator(columns.begin()),
                       std::make_move_iterator(columns.end()));
}

}  // namespace

StoredTable ResultStore::read_table(const std::string& table, const TableFilters& filters) {
  const TableSpec& spec = table_spec(table);
  std::string columns;
  for (const auto& c : spec.columns)
    columns += fmt::format("{}t.{}", columns.empty() ? "" : ", ", c.name);
  // The run's table only where a filter names one of the run's columns.
  const bool by_run = std::any_of(filters.begin(), filters.end(), [&](const auto& filter) {
    return !find_column(spec.columns, filter.first) && find_column(run_filters, filter.first);
  });
  const std::string sql =
      fmt::format("SELECT {} FROM {} t{} WHERE 1{} ORDER BY {}", columns, spec.name,
                  spec.of_run && by_run ? " JOIN runs r ON r.run_key = t.run_key" : "",
                  where_clause(table, filters, allowed_filters(spec)), spec.order);
  auto st = db_.prepare(sql);
  bind_filters(st, filters);
  StoredTable out{spec.name, 0, {}};
  for (const auto& c : spec.columns) out.columns.push_back({c.name, c.type, {}, {}, {}});
  while (st.step()) {
    for (std::size_t k = 0; k < out.columns.size(); ++k) {
      StoredColumn& c = out.columns[k];
      const int column = static_cast<int>(k);
      if (c.type == real)
        c.reals.push_back(st.real(column));
      else if (c.type == text)
        c.texts.push_back(st.is_null(column) ? std::nullopt : std::optional(st.text(column)));
      else
        c.integers.push_back(st.integer(column));
    }
    ++out.rows;
  }
  if (table == "fronts") expand_front_extras(out);
  return out;
}

}  // namespace ssmc::experiments
