// A thin RAII layer over the SQLite C API: a connection, prepared
// statements with bound values, and transactions that roll back unless
// committed. Errors become std::runtime_error with SQLite's message.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace ppipe::pipeline {

using SqlValue = std::variant<std::nullptr_t, std::int64_t, double, std::string>;

class SqliteStatement {
 public:
  SqliteStatement(sqlite3* db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& bind(int index, const SqlValue& value);  // 1-based
  bool step();  // true while a row is available
  void reset();
  int column_count() const;
  std::string column_name(int i) const;
  SqlValue column(int i) const;
  std::int64_t column_int(int i) const;
  double column_double(int i) const;
  std::string column_text(int i) const;
  bool read_only() const;

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

class SqliteConnection {
 public:
  // read_only opens with SQLITE_OPEN_READONLY: no statement can write.
  SqliteConnection(const std::filesystem::path& file, bool read_only);
  // Read-only, and touching no file at all: SQLite's `immutable=1`, which
  // creates no -wal or -shm file beside the database (a plain read-only
  // connection to a WAL database leaves both behind). Only for a database
  // no one writes while it is open: SQLite takes no lock.
  struct Immutable {};
  SqliteConnection(const std::filesystem::path& file, Immutable);
  ~SqliteConnection();
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;

  void execute(const std::string& sql);  // one or more statements, no results
  std::int64_t scalar_int(const std::string& sql);
  SqliteStatement prepare(const std::string& sql) { return SqliteStatement(db_, sql); }
  std::int64_t last_insert_id() const { return sqlite3_last_insert_rowid(db_); }
  sqlite3* handle() { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

// BEGIN IMMEDIATE on construction (takes the write lock at once, so two
// processes never deadlock upgrading), ROLLBACK unless commit() was called.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteConnection& connection);
  ~SqliteTransaction();
  void commit();

 private:
  SqliteConnection& connection_;
  bool done_ = false;
};

}  // namespace ppipe::pipeline
