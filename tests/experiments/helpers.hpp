#pragma once
// Shared by the experiment tests: temporary folders, child processes and a canonical dump of a
// result database that leaves out what legitimately differs between two runs (timings, hosts).
#include <filesystem>
#include <string>
#include <vector>

namespace ssmc::experiments::testing {

// A fresh folder under the system temp folder, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& path, const std::string& text);
std::string read_bytes(const std::filesystem::path& path);

// Starts `args` (args[0] is the program) with stdout and stderr to `log`; returns its pid.
int spawn(const std::vector<std::string>& args, const std::filesystem::path& log);
// Waits for the child; returns its exit code, or 128 + signal when a signal ended it.
int wait_for(int pid);
int run(const std::vector<std::string>& args, const std::filesystem::path& log);
// `mpirun --oversubscribe -np RANKS COMMAND...` as docs/experiments.md gives it, with
// --allow-run-as-root when the test runs as root.
std::vector<std::string> mpirun(int ranks, const std::vector<std::string>& command);

// Every table's content in key order, one line per row, without timings (wall_s, started_at,
// finished_at, registered_at, created_at, latency_* and train_s metrics), host and worker.
std::string canonical_dump(const std::filesystem::path& database);
// Number of runs with status 'done' (0 while the file does not exist yet).
long long done_runs(const std::filesystem::path& database);

// A small study on the default scenario (reference rates and scripted policies) whose cells take
// a few tenths of a second each.
std::string small_study(const std::string& name, int seeds, bool with_greedy);

}  // namespace ssmc::experiments::testing
