// `ppipe query "SQL"`: read-only SQL on the results database.
#include <sqlite3.h>

#include <filesystem>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/table_printer.h"
#include "pipeline/results_database.h"
#include "pipeline/workspace.h"

namespace ppipe::cli {

namespace {

struct QueryArguments {
  std::string sql;
  std::string store = ".ppipe";
  bool csv = false;
  bool json = false;
};

int query(const QueryArguments& args) {
  const auto database_file = std::filesystem::path(args.store) / "results.sqlite";
  if (!std::filesystem::exists(database_file)) {
    if (!std::filesystem::exists(std::filesystem::path(args.store) / "FORMAT")) {
      throw std::invalid_argument("no store at " + args.store + " (use --store DIR)");
    }
    pipeline::open_workspace(args.store);  // rebuilds the missing database
  }
  // Opened read-only: SQLite itself refuses any write, whatever the SQL.
  pipeline::SqliteConnection connection(database_file, /*read_only=*/true);
  try {
    connection.scalar_int("PRAGMA user_version");  // SQLite reads the file only when asked
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(pipeline::with_rebuild_hint(database_file, e.what()));
  }
  const char* tail = nullptr;
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(connection.handle(), args.sql.c_str(), -1, &raw, &tail) != SQLITE_OK) {
    throw std::invalid_argument(std::string("SQL error: ") + sqlite3_errmsg(connection.handle()));
  }
  sqlite3_finalize(raw);
  // Empty, blank or comment-only SQL prepares to no statement at all.
  if (!raw) throw std::invalid_argument("no SQL statement given");
  if (tail && std::string(tail).find_first_not_of(" \t\r\n;") != std::string::npos) {
    throw std::invalid_argument("one SQL statement at a time");
  }
  auto statement = connection.prepare(args.sql);
  if (!statement.read_only()) {
    throw std::invalid_argument("refused: ppipe query only reads; this statement would write");
  }
  ResultTable table;
  for (int c = 0; c < statement.column_count(); ++c) table.columns.push_back(statement.column_name(c));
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
  command->add_option("sql", args->sql, "one SELECT statement (tables: docs/database.md)")->required();
  command->add_option("--store", args->store, "the store folder")->capture_default_str();
  auto* csv = command->add_flag("--csv", args->csv, "print CSV");
  command->add_flag("--json", args->json, "print a JSON list of objects")->excludes(csv);
  command->callback([args, &exit_code] {
    make_absolute(args->store);
    exit_code = guarded("query", [&] { return query(*args); });
  });
}

}  // namespace ppipe::cli
