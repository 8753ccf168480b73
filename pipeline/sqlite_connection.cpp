#include "pipeline/sqlite_connection.h"

#include <cstdio>
#include <stdexcept>

namespace ppipe::pipeline {

namespace {

[[noreturn]] void fail(sqlite3* db, const std::string& what) {
  throw std::runtime_error(what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}

}  // namespace

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
    fail(db, "SQL error");
  }
  if (!statement_) throw std::runtime_error("SQL error: empty statement");
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(statement_); }

SqliteStatement& SqliteStatement::bind(int index, const SqlValue& value) {
  int rc = SQLITE_OK;
  if (std::holds_alternative<std::nullptr_t>(value)) {
    rc = sqlite3_bind_null(statement_, index);
  } else if (auto i = std::get_if<std::int64_t>(&value)) {
    rc = sqlite3_bind_int64(statement_, index, *i);
  } else if (auto d = std::get_if<double>(&value)) {
    rc = sqlite3_bind_double(statement_, index, *d);
  } else {
    const auto& s = std::get<std::string>(value);
    rc = sqlite3_bind_text(statement_, index, s.c_str(), static_cast<int>(s.size()),
                           SQLITE_TRANSIENT);
  }
  if (rc != SQLITE_OK) fail(db_, "SQL bind");
  return *this;
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, "SQL error");
}

void SqliteStatement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

int SqliteStatement::column_count() const { return sqlite3_column_count(statement_); }

std::string SqliteStatement::column_name(int i) const {
  return sqlite3_column_name(statement_, i);
}

SqlValue SqliteStatement::column(int i) const {
  switch (sqlite3_column_type(statement_, i)) {
    case SQLITE_NULL: return nullptr;
    case SQLITE_INTEGER: return static_cast<std::int64_t>(sqlite3_column_int64(statement_, i));
    case SQLITE_FLOAT: return sqlite3_column_double(statement_, i);
    default: return column_text(i);
  }
}

std::int64_t SqliteStatement::column_int(int i) const { return sqlite3_column_int64(statement_, i); }

double SqliteStatement::column_double(int i) const { return sqlite3_column_double(statement_, i); }

std::string SqliteStatement::column_text(int i) const {
  const auto* text = sqlite3_column_text(statement_, i);
  return text ? reinterpret_cast<const char*>(text) : "";
}

bool SqliteStatement::read_only() const { return sqlite3_stmt_readonly(statement_) != 0; }

SqliteConnection::SqliteConnection(const std::filesystem::path& file, bool read_only) {
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(file.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open database " + file.string() + ": " + message);
  }
  // Concurrent campaigns on one store take turns at the write lock.
  sqlite3_busy_timeout(db_, 60000);
}

SqliteConnection::SqliteConnection(const std::filesystem::path& file, Immutable) {
  // A URI names the file: its characters that a URI gives a meaning to are
  // escaped (RFC 3986), the rest pass as they are.
  std::string uri = "file:";
  for (const unsigned char c : file.string()) {
    if (c == '%' || c == '?' || c == '#' || c < 0x20 || c >= 0x7f) {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      uri += escaped;
    } else {
      uri += static_cast<char>(c);
    }
  }
  uri += "?immutable=1";
  if (sqlite3_open_v2(uri.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open database " + file.string() + ": " + message);
  }
}

SqliteConnection::~SqliteConnection() { sqlite3_close(db_); }

void SqliteConnection::execute(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error("SQL error: " + message);
  }
}

std::int64_t SqliteConnection::scalar_int(const std::string& sql) {
  SqliteStatement statement(db_, sql);
  return statement.step() ? statement.column_int(0) : 0;
}

SqliteTransaction::SqliteTransaction(SqliteConnection& connection) : connection_(connection) {
  connection_.execute("BEGIN IMMEDIATE");
}

SqliteTransaction::~SqliteTransaction() {
  if (!done_) {
    try {
      connection_.execute("ROLLBACK");
    } catch (...) {
    }
  }
}

void SqliteTransaction::commit() {
  connection_.execute("COMMIT");
  done_ = true;
}

}  // namespace ppipe::pipeline
