// Sweeps: resume, a killed sweep restarted, two sweeps on one database, MPI with two ranks, and the
// CLI's refusal of a foreign database. The child-process tests run the real `ssmc` program.
#include <signal.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>
#include <thread>

#include "helpers.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/sweep.hpp"

using namespace ssmc::experiments;
using namespace ssmc::experiments::testing;

namespace {

const std::string program = SSMC_PROGRAM;

// The reference content: the same study swept cleanly in-process on one thread.
std::string clean_dump(const TempDir& dir, const std::string& study_text) {
  const auto db = dir / "clean.db";
  SweepOptions options;
  options.jobs = 1;
  run_sweep(parse_study(study_text, "clean.toml", StudyVariant::full), db, options);
  return canonical_dump(db);
}

}  // namespace

TEST_CASE("a sweep runs every cell once; a re-run skips them all", "[sweep]") {
  TempDir dir("sweep");
  const std::string text = small_study("resume", 2, false);
  const Study study = parse_study(text, "resume.toml", StudyVariant::full);
  SweepOptions options;
  options.jobs = 2;
  const SweepSummary first = run_sweep(study, dir / "r.db", options);
  CHECK(first.cells == 12);
  CHECK(first.done == 12);
  CHECK(first.failed == 0);
  const SweepSummary second = run_sweep(study, dir / "r.db", options);
  CHECK(second.already_done == 12);
  CHECK(second.done == 0);
  // Two threads commit in another order than one, yet the content is the same.
  CHECK(canonical_dump(dir / "r.db") == clean_dump(dir, text));
}

TEST_CASE("a sweep killed mid-run resumes: finished cells are kept, the end equals a clean run",
          "[sweep]") {
  TempDir dir("kill");
  const std::string text = small_study("killed", 10, true);
  write_text(dir / "study.toml", text);
  const auto db = dir / "r.db";
  const std::vector<std::string> sweep{
      program, "sweep", (dir / "study.toml").string(), "--db", db.string(), "--jobs", "1"};
  const int pid = spawn(sweep, dir / "first.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (done_runs(db) < 12 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  CHECK(wait_for(pid) == 128 + SIGKILL);
  const long long kept = done_runs(db);
  INFO(read_bytes(dir / "first.log"));
  REQUIRE(kept >= 12);
  REQUIRE(kept < 80);  // killed before the end, or the test proves nothing

  REQUIRE(run(sweep, dir / "second.log") == 0);
  const std::string log = read_bytes(dir / "second.log");
  INFO(log);
  CHECK_THAT(log, Catch::Contains(std::to_string(kept) + " done before"));
  CHECK_THAT(log, Catch::Contains(std::to_string(80 - kept) + " run now"));
  // Each finished cell: its worker, the elapsed time and the ETA.
  CHECK_THAT(log, Catch::Contains("(thread 0; elapsed "));
  CHECK_THAT(log, Catch::Contains(", ETA "));
  CHECK(done_runs(db) == 80);
  CHECK(canonical_dump(db) == clean_dump(dir, text));
}

TEST_CASE("two sweeps on one database at once do not corrupt it", "[sweep]") {
  TempDir dir("concurrent");
  const std::string text = small_study("shared", 4, true);
  write_text(dir / "study.toml", text);
  const auto db = dir / "r.db";
  const std::vector<std::string> sweep{
      program, "sweep", (dir / "study.toml").string(), "--db", db.string(), "--jobs", "1"};
  const int a = spawn(sweep, dir / "a.log");
  const int b = spawn(sweep, dir / "b.log");
  INFO(read_bytes(dir / "a.log") + read_bytes(dir / "b.log"));
  CHECK(wait_for(a) == 0);
  CHECK(wait_for(b) == 0);
  detail::Connection check(db, SQLITE_OPEN_READONLY);
  auto integrity = check.prepare("PRAGMA integrity_check");
  REQUIRE(integrity.step());
  CHECK(integrity.text(0) == "ok");
  CHECK(done_runs(db) == 32);
  CHECK(canonical_dump(db) == clean_dump(dir, text));
}

TEST_CASE("mpirun -np 2: rank 0 owns the database, both ranks run cells", "[sweep][mpi]") {
  TempDir dir("mpi");
  const std::string text = small_study("mpi", 2, false);
  write_text(dir / "study.toml", text);
  const auto db = dir / "r.db";
  const auto command =
      mpirun(2, {program, "sweep", (dir / "study.toml").string(), "--db", db.string()});
  const int rc = run(command, dir / "mpi.log");
  const std::string log = read_bytes(dir / "mpi.log");
  INFO(log);
  REQUIRE(rc == 0);
  CHECK_THAT(log, Catch::Contains("on 2 MPI rank(s), rank 0 included"));
  CHECK_THAT(log, Catch::Contains("(rank 1; elapsed"));
  CHECK_THAT(log, Catch::Contains("(rank 0; elapsed"));
  CHECK(canonical_dump(db) == clean_dump(dir, text));
  // Resuming under MPI skips everything.
  REQUIRE(run(command, dir / "again.log") == 0);
  CHECK_THAT(read_bytes(dir / "again.log"), Catch::Contains("12 done before, 0 run now"));
}

TEST_CASE("ssmc sweep refuses a foreign database with one clear line and exit code 2", "[sweep]") {
  TempDir dir("cli-foreign");
  write_text(dir / "study.toml", small_study("cli", 1, false));
  write_text(dir / "r.db", "id,value\n1,2\n");
  const std::string before = read_bytes(dir / "r.db");
  const int rc =
      run({program, "sweep", (dir / "study.toml").string(), "--db", (dir / "r.db").string()},
          dir / "log");
  CHECK(rc == 2);
  CHECK_THAT(read_bytes(dir / "log"), Catch::Contains("not an SQLite database"));
  CHECK(read_bytes(dir / "r.db") == before);
  CHECK(run({program, "report", "--db", (dir / "r.db").string(), "--out", (dir / "out").string()},
            dir / "log2") == 2);
  CHECK(read_bytes(dir / "r.db") == before);
}

TEST_CASE("a commit that fails stops the sweep: no worker starts another cell", "[sweep]") {
  TempDir dir("stop");
  const Study study = parse_study(small_study("stop", 10, true), "stop.toml", StudyVariant::full);
  const auto path = dir / "r.db";
  ResultStore store = ResultStore::open_or_create(path);
  // Room for the experiment's row and a small run or two, none for a policy's trajectory: an early
  // commit fails with SQLITE_FULL, as on a full disk.
  std::int64_t page_count = 0;
  {
    auto pages = store.connection().prepare("PRAGMA page_count");
    REQUIRE(pages.step());
    page_count = pages.integer(0);
  }
  store.connection().execute(fmt::format("PRAGMA max_page_count = {}", page_count));
  std::ostringstream log;
  SweepOptions options;
  options.jobs = 2;
  options.log = &log;
  std::string error;
  try {
    run_sweep(study, store, options);
  } catch (const StorageError& e) {
    error = e.what();
  }
  INFO(log.str());
  CHECK_THAT(error, Catch::StartsWith("cannot write " + path.string() + ": disk full"));
  // "sweep stopped: 0 committed, F finished cell(s) not stored, N cell(s) not started"
  const auto at = log.str().find("sweep stopped: ");
  REQUIRE(at != std::string::npos);
  std::size_t committed = 0, lost = 0, not_started = 0;
  REQUIRE(std::sscanf(log.str().c_str() + at,
                      "sweep stopped: %zu committed, %zu finished cell(s) not stored, %zu cell(s) "
                      "not started",
                      &committed, &lost, &not_started) == 3);
  CHECK(committed <= 4);  // the first policy cell cannot be stored
  CHECK(committed + lost + not_started == 80);
  // At most the cell whose commit failed, one queued per worker and one running per worker.
  CHECK(lost <= 2 * options.jobs + 1);
  CHECK(done_runs(path) == static_cast<long long>(committed));
}

TEST_CASE("ssmc sweep and --status refuse a damaged database and leave it as it is", "[sweep]") {
  TempDir dir("cli-damaged");
  write_text(dir / "study.toml", small_study("damaged", 2, false));
  const auto db = dir / "r.db";
  const std::vector<std::string> sweep{program, "sweep",     (dir / "study.toml").string(),
                                       "--db",  db.string(), "--silent"};
  REQUIRE(run(sweep, dir / "first.log") == 0);
  // dd if=/dev/urandom of=r.db bs=4096 seek=N count=1 conv=notrunc, N the middle page
  std::string bytes = read_bytes(db);
  REQUIRE(bytes.size() >= 8 * 4096);
  std::mt19937 random(7);
  for (std::size_t k = 0; k < 4096; ++k)
    bytes[bytes.size() / 4096 / 2 * 4096 + k] = static_cast<char>(random());
  write_text(db, bytes);

  CHECK(run(sweep, dir / "again.log") == 2);
  const std::string again = read_bytes(dir / "again.log");
  INFO(again);
  CHECK_THAT(again, Catch::StartsWith("ssmc: error: " + db.string() + ": corrupt SQLite database"));
  CHECK(std::count(again.begin(), again.end(), '\n') == 1);
  CHECK(read_bytes(db) == bytes);

  CHECK(run({program, "sweep", "--status", "--db", db.string()}, dir / "status.log") == 2);
  CHECK_THAT(read_bytes(dir / "status.log"), Catch::Contains("corrupt SQLite database"));
  CHECK(read_bytes(db) == bytes);
}
