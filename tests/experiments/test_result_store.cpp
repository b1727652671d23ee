// The SQLite result store: creation, commits, refusal of foreign or corrupt files.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/sweep.hpp"

using namespace ssmc::experiments;
using namespace ssmc::experiments::testing;

namespace {

std::string refusal_of(const std::filesystem::path& path) {
  try {
    ResultStore::open_or_create(path);
  } catch (const ForeignDatabaseError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a new store carries the application id and schema version", "[store]") {
  TempDir dir("store");
  const auto path = dir / "r.db";
  { ResultStore::open_or_create(path); }
  REQUIRE(std::filesystem::exists(path));
  detail::Connection db(path, SQLITE_OPEN_READONLY);
  auto app = db.prepare("PRAGMA application_id");
  REQUIRE(app.step());
  CHECK(app.integer(0) == result_store_application_id);
  auto mode = db.prepare("PRAGMA journal_mode");
  REQUIRE(mode.step());
  CHECK(mode.text(0) == "wal");
  auto version = db.prepare("SELECT value FROM meta WHERE key = 'schema_version'");
  REQUIRE(version.step());
  CHECK(version.text(0) == "1");
  // Reopening accepts it, and nothing beside it is left over from the atomic creation.
  CHECK(refusal_of(path) == "accepted");
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    CHECK(entry.path().filename().string().find(".creating.") == std::string::npos);
}

TEST_CASE("a foreign or corrupt file is refused and left byte for byte untouched", "[store]") {
  TempDir dir("foreign");
  SECTION("not SQLite") {
    const auto path = dir / "notes.db";
    write_text(path, "these are my notes, not a database\n");
    const std::string before = read_bytes(path);
    CHECK_THAT(refusal_of(path), Catch::Contains("not an SQLite database"));
    CHECK(read_bytes(path) == before);
  }
  SECTION("an empty file") {
    const auto path = dir / "empty.db";
    write_text(path, "");
    CHECK_THAT(refusal_of(path), Catch::Contains("not an SQLite database"));
    CHECK(std::filesystem::file_size(path) == 0);
  }
  SECTION("SQLite of another program") {
    const auto path = dir / "other.db";
    {
      detail::Connection db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
      db.execute("CREATE TABLE runs(x); INSERT INTO runs VALUES (42);");
    }
    const std::string before = read_bytes(path);
    CHECK_THAT(refusal_of(path), Catch::Contains("not an ssmc result store"));
    CHECK(read_bytes(path) == before);
    CHECK(!std::filesystem::exists(dir / "other.db-wal"));
  }
  SECTION("our application id without our schema") {
    const auto path = dir / "lookalike.db";
    {
      detail::Connection db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
      db.execute("PRAGMA application_id = 1397968195; CREATE TABLE t(x);");
    }
    const std::string before = read_bytes(path);
    CHECK_THAT(refusal_of(path), Catch::Contains("refusing to touch it"));
    CHECK(read_bytes(path) == before);
  }
  SECTION("our store, corrupted") {
    const auto path = dir / "corrupt.db";
    { ResultStore::open_or_create(path); }
    std::string bytes = read_bytes(path);
    REQUIRE(bytes.size() > 4096);
    for (std::size_t k = 100; k < 4096; ++k) bytes[k] = static_cast<char>(0xA5);  // page 1 body
    write_text(path, bytes);
    CHECK_THAT(refusal_of(path), Catch::Contains("refusing to touch it"));
    CHECK(read_bytes(path) == bytes);
  }
}

TEST_CASE("a commit is one run; a done run is never replaced, a failed one is", "[store]") {
  TempDir dir("commit");
  const Study study =
      parse_study(small_study("commit", 1, false), "commit.toml", StudyVariant::full);
  const auto cells = expand_cells(study);
  REQUIRE(cells.size() == 2 * 3);
  ResultStore store = ResultStore::open_or_create(dir / "r.db");
  store.register_experiment(study, cells.size());

  RunRecord failed;
  failed.done = false;
  failed.error = "boom";
  CHECK(store.commit(cells[1], nullptr, failed));
  CHECK(!store.is_done(cells[1].key));
  auto status = store.status();
  REQUIRE(status.size() == 1);
  CHECK(status[0].failed == 1);

  const CellResult result = run_cell(cells[1]);
  CHECK(store.commit(cells[1], &result, RunRecord{}));
  CHECK(store.is_done(cells[1].key));
  CHECK(!store.commit(cells[1], &result, RunRecord{}));  // already done: left as it is
  status = store.status();
  CHECK(status[0].done == 1);
  CHECK(status[0].failed == 0);
  CHECK(status[0].run_count == 6);
  CHECK(store.done_keys("commit") == std::set<std::string>{cells[1].key});

  auto count = store.connection().prepare("SELECT COUNT(*) FROM curves WHERE run_key = ?1");
  count.bind(1, cells[1].key);
  REQUIRE(count.step());
  CHECK(count.integer(0) == 2 * 40);  // secrecy and energy per slot, T = 40
}

TEST_CASE("results survive the MPI message format unchanged", "[store]") {
  const Study study = parse_study(small_study("json", 1, false), "json.toml", StudyVariant::full);
  const auto cells = expand_cells(study);
  const CellResult a = run_cell(cells[1]);
  const CellResult b = cell_result_from_json(nlohmann::json::parse(to_json(a).dump()));
  CHECK(a.metrics == b.metrics);
  REQUIRE(a.curves.size() == b.curves.size());
  for (std::size_t k = 0; k < a.curves.size(); ++k) {
    CHECK(a.curves[k].x == b.curves[k].x);
    CHECK(a.curves[k].y == b.curves[k].y);
  }
  REQUIRE(b.front);
  CHECK(a.front->points.at(0).objectives == b.front->points.at(0).objectives);
  CHECK(a.trajectory_csv == b.trajectory_csv);
}

namespace {

// A store with `seeds` x 6 committed runs (several dozen pages, trajectories in overflow pages).
void fill_store(const std::filesystem::path& path, int seeds) {
  const Study study =
      parse_study(small_study("fill", seeds, false), "fill.toml", StudyVariant::full);
  const auto cells = expand_cells(study);
  ResultStore store = ResultStore::open_or_create(path);
  store.register_experiment(study, cells.size());
  for (const auto& cell : cells) {
    const CellResult result = run_cell(cell);
    store.commit(cell, &result, RunRecord{});
  }
}

// The reproducer of the issue: 4 KB of seeded random bytes over the page in the middle.
void overwrite_middle_page(const std::filesystem::path& path, std::uint32_t seed) {
  std::string bytes = read_bytes(path);
  REQUIRE(bytes.size() >= 8 * 4096);
  const std::size_t page = bytes.size() / 4096 / 2;
  std::uint32_t state = seed;
  for (std::size_t k = 0; k < 4096; ++k) {
    state = state * 1664525u + 1013904223u;
    bytes[page * 4096 + k] = static_cast<char>(state >> 24);
  }
  write_text(path, bytes);
}

}  // namespace

TEST_CASE("a store with a damaged page in its middle is refused untouched, in one line",
          "[store]") {
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    INFO("seed " << seed);
    TempDir dir("damaged");
    const auto path = dir / "r.db";
    fill_store(path, 2);
    overwrite_middle_page(path, seed);
    const std::string before = read_bytes(path);
    // The writer and the readers (status, report) refuse it alike.
    std::string message;
    try {
      ResultStore::open_or_create(path);
    } catch (const CorruptDatabaseError& e) {
      message = e.what();
    }
    INFO(message);
    CHECK_THAT(message, Catch::StartsWith(path.string() + ": corrupt SQLite database (") &&
                            Catch::Contains("refusing to touch it"));
    CHECK(message.find('\n') == std::string::npos);
    CHECK_THROWS_AS(ResultStore::open_existing(path), CorruptDatabaseError);
    CHECK(read_bytes(path) == before);
  }
}

TEST_CASE("a full disk or a read-only store is named as such, never as corruption", "[store]") {
  TempDir dir("storage");
  const auto path = dir / "r.db";
  const Study study =
      parse_study(small_study("storage", 1, false), "storage.toml", StudyVariant::full);
  auto cells = expand_cells(study);
  // a policy cell: its trajectory needs pages of its own
  cells.erase(
      std::remove_if(cells.begin(), cells.end(), [](const Cell& c) { return c.kind != "policy"; }),
      cells.end());
  REQUIRE(!cells.empty());
  const CellResult result = run_cell(cells[0]);
  ResultStore store = ResultStore::open_or_create(path);
  store.register_experiment(study, cells.size());
  std::int64_t page_count = 0;
  {
    auto pages = store.connection().prepare("PRAGMA page_count");
    REQUIRE(pages.step());
    page_count = pages.integer(0);
  }

  SECTION("no room for another page: SQLITE_FULL") {
    // SQLite answers a full disk and a full max_page_count with the same SQLITE_FULL.
    store.connection().execute(fmt::format("PRAGMA max_page_count = {}", page_count));
    try {
      store.commit(cells[0], &result, RunRecord{});
      FAIL("the commit went through");
    } catch (const StorageError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith("cannot write " + path.string() + ": disk full"));
      CHECK_THAT(e.what(), !Catch::Contains("corrupt"));
    }
    CHECK(!store.is_done(cells[0].key));  // nothing of the run is kept
  }
  SECTION("a read-only connection") {
    store.connection().execute("PRAGMA query_only = 1");
    try {
      store.commit(cells[0], &result, RunRecord{});
      FAIL("the commit went through");
    } catch (const StorageError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith("cannot write " + path.string() + ": read-only"));
    }
  }
}

TEST_CASE("a store that cannot be created says why, not that a file is corrupt", "[store]") {
  TempDir dir("codes");
  const std::filesystem::path missing_dir = dir / "no" / "such" / "folder" / "r.db";
  try {
    ResultStore::open_or_create(missing_dir);
    FAIL("created a database in a folder that does not exist");
  } catch (const StorageError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("cannot create " + missing_dir.string() + ": "));
    CHECK_THAT(e.what(), !Catch::Contains("corrupt"));
  }
}

TEST_CASE("a checkpoint puts committed runs in the .db file itself; a sweep ends with one",
          "[store]") {
  TempDir dir("checkpoint");
  const Study study =
      parse_study(small_study("checkpoint", 1, false), "checkpoint.toml", StudyVariant::full);
  const auto cells = expand_cells(study);
  ResultStore store = ResultStore::open_or_create(dir / "r.db");
  store.register_experiment(study, cells.size());
  const CellResult result = run_cell(cells[0]);
  REQUIRE(store.commit(cells[0], &result, RunRecord{}));
  // What a user gets who copies the .db file alone while the store is open (or whose -wal file
  // is lost): the commit is not in it yet, so this test can tell a checkpoint from none.
  const auto copy_alone = [&](const std::string& name) {
    std::filesystem::copy_file(dir / "r.db", dir / name);
    return done_runs(dir / name);
  };
  CHECK(copy_alone("before.db") == 0);
  store.checkpoint();
  CHECK(copy_alone("after.db") == 1);

  SweepOptions options;
  options.jobs = 1;
  options.checkpoint_after_s = 1e9;  // never mid-sweep: the end of the sweep checkpoints
  const SweepSummary summary = run_sweep(study, store, options);
  CHECK(summary.done == cells.size() - 1);
  CHECK(copy_alone("swept.db") == static_cast<long long>(cells.size()));
}

namespace {

// Whether some process other than the caller holds SQLite's SHARED lock on the database file (the
// byte range SHARED_FIRST = PENDING_BYTE + 2, 510 bytes, of SQLite's unix VFS): asked from a
// forked child, since F_GETLK does not report the caller's own locks.
bool shared_lock_held_by_parent(const std::filesystem::path& db) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(db.c_str(), O_RDONLY);
    if (fd < 0) ::_exit(2);
    struct flock probe {};
    probe.l_type = F_WRLCK;
    probe.l_whence = SEEK_SET;
    probe.l_start = 0x40000000 + 2;
    probe.l_len = 510;
    if (::fcntl(fd, F_GETLK, &probe) != 0) ::_exit(2);
    ::_exit(probe.l_type == F_UNLCK ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) != 2);
  return WEXITSTATUS(status) == 1;
}

}  // namespace

TEST_CASE("a second store on the same file in one process keeps SQLite's locks", "[store]") {
  // A sweep opens the database, then one read connection per worker. Reading the file's header
  // for that second open used to close a descriptor of the file, which drops every POSIX lock of
  // the process: another sweep closing its last connection then checkpointed and deleted the -wal
  // and -shm files under the running one, whose next commit failed as "malformed".
  TempDir dir("locks");
  const auto db = dir / "r.db";
  ResultStore store = ResultStore::open_or_create(db);
  REQUIRE(shared_lock_held_by_parent(db));  // SQLite in WAL mode holds it while open
  {
    ResultStore reader = ResultStore::open_existing(db, IntegrityCheck::skip);
    CHECK(shared_lock_held_by_parent(db));
  }
  CHECK(shared_lock_held_by_parent(db));
  // Another process that opens and closes the database leaves the -wal file of the one that
  // still has it open.
  REQUIRE(std::filesystem::exists(db.string() + "-wal"));
  CHECK(run({SSMC_PROGRAM, "sweep", "--status", "--db", db.string()}, dir / "status.log") == 0);
  CHECK(std::filesystem::exists(db.string() + "-wal"));
  CHECK(shared_lock_held_by_parent(db));
}
