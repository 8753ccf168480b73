// `ppipe query "SQL"` or `ppipe query -f FILE|-`: read-only SQL on the
// results database.
#include <fmt/format.h>
#include <sqlite3.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/cli/table_printer.h"
#include "pipeline/read_only_database.h"
#include "pipeline/results_database.h"

namespace ppipe::cli {

namespace {

struct QueryArguments {
  std::string sql;
  std::string sql_file;  // -f: a file, or "-" for standard input
  std::string store;
  bool csv = false;
  bool json = false;
};

std::string sql_text(const QueryArguments& args) {
  if (args.sql_file.empty()) return args.sql;
  if (args.sql_file == "-") {
    return std::string(std::istreambuf_iterator<char>(std::cin), {});
  }
  if (std::filesystem::is_directory(args.sql_file)) {
    throw std::invalid_argument("-f " + args.sql_file + ": it is a folder, not a file of SQL");
  }
  std::ifstream in(args.sql_file, std::ios::binary);
  if (!in) throw std::invalid_argument("-f " + args.sql_file + ": cannot read it");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A JSON object holds each name once: a second column of the same name
// would silently replace the first.
void require_distinct_columns(const std::vector<std::string>& columns) {
  std::set<std::string> seen;
  for (const auto& name : columns) {
    if (!seen.insert(name).second) {
      throw std::invalid_argument("--json: the column name '" + name +
                                  "' appears twice in the result; give one of them another "
                                  "name with AS (e.g. SELECT a.value AS value_a, b.value AS "
                                  "value_b ...)");
    }
  }
}

// A database written by an older ppipe is read as it is (the query
// writes nothing), but lacks what its schema version added: say so, and
// how to get it.
std::string older_schema_note(const std::filesystem::path& store,
                              pipeline::SqliteConnection& connection) {
  const auto version = connection.scalar_int("PRAGMA user_version");
  if (version >= pipeline::kDatabaseSchemaVersion) return "";
  return fmt::format(
      "{} has schema version {}, this ppipe writes {} (version 2 added scene_summary, the "
      "swept parameters as columns of ensemble_stats and variability, and the renamed "
      "results' old names in results; version 3 the campaigns' provenance); the next `ppipe run RECIPE` rebuilds it from the store, or "
      "delete it and run the query again",
      (store / "results.sqlite").string(), version, pipeline::kDatabaseSchemaVersion);
}

int query(const QueryArguments& args) {
  const std::string sql = sql_text(args);
  const auto store = locate_store(args.store, "", StoreNeed::Existing);
  // Opened read-only: SQLite itself refuses any write, whatever the SQL.
  const auto connection = pipeline::open_results_for_reading(store);
  const std::string older = older_schema_note(store, *connection);
  if (!older.empty()) std::fprintf(stderr, "ppipe: note: %s\n", older.c_str());
  const char* tail = nullptr;
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(connection->handle(), sql.c_str(), -1, &raw, &tail) != SQLITE_OK) {
    std::string message = std::string("SQL error: ") + sqlite3_errmsg(connection->handle());
    if (!older.empty()) message += " (" + older + ")";
    throw std::invalid_argument(message);
  }
  sqlite3_finalize(raw);
  // Empty, blank or comment-only SQL prepares to no statement at all.
  if (!raw) throw std::invalid_argument("no SQL statement given");
  if (tail && std::string(tail).find_first_not_of(" \t\r\n;") != std::string::npos) {
    throw std::invalid_argument("one SQL statement at a time");
  }
  auto statement = connection->prepare(sql);
  if (!statement.read_only()) {
    throw std::invalid_argument("refused: ppipe query only reads; this statement would write");
  }
  ResultTable table;
  for (int c = 0; c < statement.column_count(); ++c) table.columns.push_back(statement.column_name(c));
  if (args.json) require_distinct_columns(table.columns);
  try {
    while (statement.step()) {
      std::vector<pipeline::SqlValue> row;
      for (int c = 0; c < statement.column_count(); ++c) row.push_back(statement.column(c));
      table.rows.push_back(std::move(row));
    }
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  print_table(stdout, table,
              args.csv ? TableFormat::Csv : args.json ? TableFormat::Json : TableFormat::Aligned);
  return kExitOk;
}

}  // namespace

void add_query_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<QueryArguments>();
  CLI::App* command = app.add_subcommand("query", "Read-only SQL on the results database");
  auto* sql =
      command->add_option("sql", args->sql, "one SELECT statement (tables: docs/database.md)");
  command
      ->add_option("-f,--file", args->sql_file,
                   "read the SQL from FILE, or from standard input with -")
      ->excludes(sql);
  command->add_option("--store", args->store,
                      "the store folder (default: $PPIPE_STORE, else the nearest .ppipe at or "
                      "above the current folder)");
  auto* csv = command->add_flag("--csv", args->csv, "print CSV");
  command->add_flag("--json", args->json, "print a JSON list of objects, columns in SELECT order")
      ->excludes(csv);
  command->callback([args, sql, &exit_code] {
    make_absolute(args->store);
    make_absolute(args->sql_file);
    exit_code = guarded("query", [&] {
      if (sql->count() == 0 && args->sql_file.empty()) {
        throw std::invalid_argument(
            "no SQL given: pass it as an argument, or -f FILE (- for standard input)");
      }
      return query(*args);
    });
  });
}

}  // namespace ppipe::cli
