#pragma once
// A thin RAII layer over the SQLite C API: one connection, prepared statements, and errors as
// exceptions that carry SQLite's own message. The result store's: it is installed (not under
// detail/) only because ResultStore holds a Connection and hands it to raw queries
// (ResultStore::connection()); its namespace says it is no API of its own.
#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ssmc::experiments::detail {

// Carries SQLite's extended result code and the operating system's errno of the failed call (0
// when SQLite did not reach the system), so the store can tell a full disk or a read-only place
// from a corrupt file.
class SqliteError : public std::runtime_error {
 public:
  explicit SqliteError(const std::string& message, int code = SQLITE_ERROR, int system_errno = 0)
      : std::runtime_error(message), code_(code), system_errno_(system_errno) {}
  int code() const { return code_; }  // extended; code() & 0xff is the primary code
  int system_errno() const { return system_errno_; }

 private:
  int code_;
  int system_errno_;
};

class Statement;

class Connection {
 public:
  // flags: SQLITE_OPEN_READONLY or SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE.
  Connection(const std::filesystem::path& path, int flags);
  ~Connection();
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void execute(std::string_view sql);  // one or more statements without results
  Statement prepare(std::string_view sql);
  sqlite3* handle() const { return db_; }
  const std::filesystem::path& path() const { return path_; }
  [[noreturn]] void fail(std::string_view what) const;

 private:
  void release();

  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
  // The file's (device, inode) while this connection is counted as open (see
  // process_has_connection).
  std::optional<std::pair<std::uint64_t, std::uint64_t>> file_;
};

// Whether a Connection of this process is open on the file `path` names. POSIX advisory locks
// belong to the process and a close() of *any* descriptor of the file drops them all, so code
// that reads the file itself (the header check of result_store.cpp) must not open it while
// SQLite holds its locks there: a sweep that lost its SHARED lock lets another process, closing
// its last connection, checkpoint and delete the -wal and -shm files under it, and its next commit
// fails as "database disk image is malformed" (SQLite, "How To Corrupt An SQLite Database File",
// 2.2; it happened to the comparison's paper run).
bool process_has_connection(const std::filesystem::path& path);

class Statement {
 public:
  Statement(Connection& connection, std::string_view sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;

  // Parameters are 1-based, as in SQLite.
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind_null(int index);
  // True while a row is available; false when done.
  bool step();
  void run();  // step to completion, for statements without results
  void reset();

  std::int64_t integer(int column) const;
  double real(int column) const;  // NULL reads as NaN
  std::string text(int column) const;
  bool is_null(int column) const;
  int column_count() const { return sqlite3_column_count(stmt_); }

 private:
  Connection* connection_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE (takes the write lock at once, waiting up to the busy timeout); rolls back in
// the destructor unless commit() ran.
class Transaction {
 public:
  explicit Transaction(Connection& connection);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& connection_;
  bool open_ = true;
};

}  // namespace ssmc::experiments::detail
