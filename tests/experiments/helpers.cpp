#include "helpers.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "ssmc/experiments/sqlite.hpp"

namespace ssmc::experiments::testing {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& tag) {
  std::random_device rd;
  path_ = fs::temp_directory_path() / fmt::format("ssmc-{}-{}-{:x}", tag, ::getpid(), rd());
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(int pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) throw std::runtime_error("waitpid failed");
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

int run(const std::vector<std::string>& args, const fs::path& log) {
  return wait_for(spawn(args, log));
}

std::vector<std::string> mpirun(int ranks, const std::vector<std::string>& command) {
  std::vector<std::string> args{SSMC_MPIRUN};
  if (::geteuid() == 0) args.push_back("--allow-run-as-root");
  for (const std::string& a :
       {std::string("--oversubscribe"), std::string("-np"), std::to_string(ranks)})
    args.push_back(a);
  args.insert(args.end(), command.begin(), command.end());
  return args;
}

std::string canonical_dump(const fs::path& database) {
  detail::Connection db(database, SQLITE_OPEN_READONLY);
  sqlite3_busy_timeout(db.handle(), 60000);
  const std::vector<std::string> queries{
      "SELECT experiment, study, variant, description, definition, run_count FROM experiments "
      "ORDER BY experiment",
      "SELECT * FROM cells ORDER BY experiment, parameters_hash",
      "SELECT run_key, experiment, parameters_hash, solver, kind, name, options, seed, "
      "scenario_hash, status, error FROM runs ORDER BY run_key",
      "SELECT * FROM metrics WHERE name NOT LIKE 'latency%' AND name != 'train_s' ORDER BY "
      "run_key, name",
      "SELECT * FROM evaluations ORDER BY run_key, idx",
      "SELECT * FROM curves ORDER BY run_key, curve, idx",
      "SELECT * FROM fronts ORDER BY run_key, idx",
      "SELECT * FROM trajectories ORDER BY run_key"};
  std::string out;
  for (const auto& q : queries) {
    out += q + "\n";
    auto st = db.prepare(q);
    while (st.step()) {
      for (int c = 0; c < st.column_count(); ++c)
        out += (c ? "|" : "") + (st.is_null(c) ? std::string("NULL") : st.text(c));
      out += "\n";
    }
  }
  return out;
}

long long done_runs(const fs::path& database) {
  if (!fs::exists(database)) return 0;
  try {
    detail::Connection db(database, SQLITE_OPEN_READONLY);
    sqlite3_busy_timeout(db.handle(), 10000);
    auto st = db.prepare("SELECT COUNT(*) FROM runs WHERE status = 'done'");
    return st.step() ? st.integer(0) : 0;
  } catch (const detail::SqliteError&) {
    return 0;  // the schema is not there yet
  }
}

std::string small_study(const std::string& name, int seeds, bool with_greedy) {
  std::string list;
  for (int s = 1; s <= seeds; ++s) list += (s > 1 ? ", " : "") + std::to_string(s);
  std::string text = fmt::format(R"(name = "{}"
seeds = [{}]
[grid]
radio.interference_limit_dbm = [-86, -74]
[[solver]]
kind = "reference"
name = "optimal"
[[solver]]
kind = "policy"
name = "hover"
[[solver]]
kind = "policy"
name = "random"
)",
                                 name, list);
  if (with_greedy) text += "[[solver]]\nkind = \"policy\"\nname = \"greedy\"\n";
  return text;
}

}  // namespace ssmc::experiments::testing
