#include "ssmc/experiments/sqlite.hpp"

#include <sys/stat.h>

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <utility>

namespace ssmc::experiments::detail {

namespace {

using FileId = std::pair<std::uint64_t, std::uint64_t>;

std::optional<FileId> file_id(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileId{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
}

// The files this process has Connections open on, with their counts.
struct OpenFiles {
  std::mutex mutex;
  std::map<FileId, int> count;
};
OpenFiles& open_files() {
  static OpenFiles files;
  return files;
}

}  // namespace

bool process_has_connection(const std::filesystem::path& path) {
  const auto id = file_id(path);
  if (!id) return false;
  OpenFiles& files = open_files();
  std::lock_guard lock(files.mutex);
  const auto it = files.count.find(*id);
  return it != files.count.end() && it->second > 0;
}

Connection::Connection(const std::filesystem::path& path, int flags) : path_(path) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    const int code = db_ ? sqlite3_extended_errcode(db_) : rc;
    const int system_errno = db_ ? sqlite3_system_errno(db_) : 0;
    sqlite3_close(db_);
    db_ = nullptr;
    throw SqliteError(path.string() + ": cannot open: " + message, code, system_errno);
  }
  sqlite3_extended_result_codes(db_, 1);
  file_ = file_id(path);
  if (file_) {
    OpenFiles& files = open_files();
    std::lock_guard lock(files.mutex);
    ++files.count[*file_];
  }
}

void Connection::release() {
  if (db_) sqlite3_close_v2(db_);
  db_ = nullptr;
  if (file_) {
    OpenFiles& files = open_files();
    std::lock_guard lock(files.mutex);
    if (--files.count[*file_] <= 0) files.count.erase(*file_);
  }
  file_.reset();
}

Connection::~Connection() {
  release();
}

Connection::Connection(Connection&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)),
      path_(std::move(other.path_)),
      file_(std::exchange(other.file_, std::nullopt)) {}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    release();
    db_ = std::exchange(other.db_, nullptr);
    path_ = std::move(other.path_);
    file_ = std::exchange(other.file_, std::nullopt);
  }
  return *this;
}

void Connection::fail(std::string_view what) const {
  throw SqliteError(path_.string() + ": " + std::string(what) + ": " + sqlite3_errmsg(db_),
                    sqlite3_extended_errcode(db_), sqlite3_system_errno(db_));
}

void Connection::execute(std::string_view sql) {
  char* message = nullptr;
  const std::string text(sql);
  if (sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string error = message ? message : "unknown error";
    sqlite3_free(message);
    throw SqliteError(path_.string() + ": " + error + " (in: " + text.substr(0, 60) + ")",
                      sqlite3_extended_errcode(db_), sqlite3_system_errno(db_));
  }
}

Statement Connection::prepare(std::string_view sql) {
  return Statement(*this, sql);
}

Statement::Statement(Connection& connection, std::string_view sql) : connection_(&connection) {
  if (sqlite3_prepare_v2(connection.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_,
                         nullptr) != SQLITE_OK)
    connection.fail("cannot prepare '" + std::string(sql.substr(0, 60)) + "'");
}

Statement::~Statement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& other) noexcept
    : connection_(other.connection_), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK) connection_->fail("bind");
  return *this;
}

Statement& Statement::bind(int index, double value) {
  const int rc = std::isnan(value) ? sqlite3_bind_null(stmt_, index)
                                   : sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) connection_->fail("bind");
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  if (sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                        SQLITE_TRANSIENT) != SQLITE_OK)
    connection_->fail("bind");
  return *this;
}

Statement& Statement::bind_null(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) connection_->fail("bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  connection_->fail("step");
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::integer(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double Statement::real(int column) const {
  if (is_null(column)) return std::numeric_limits<double>::quiet_NaN();
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::text(int column) const {
  const auto* p = sqlite3_column_text(stmt_, column);
  if (!p) return {};
  return std::string(reinterpret_cast<const char*>(p),
                     static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

bool Statement::is_null(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

Transaction::Transaction(Connection& connection) : connection_(connection) {
  connection_.execute("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (open_) sqlite3_exec(connection_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  connection_.execute("COMMIT");
  open_ = false;
}

}  // namespace ssmc::experiments::detail
