#include "pipeline/read_only_database.h"

#include "pipeline/results_database.h"
#include "pipeline/workspace.h"

namespace fs = std::filesystem;

namespace ppipe::pipeline {

std::unique_ptr<SqliteConnection> open_untouched(const fs::path& file) {
  const bool writer_present = fs::exists(file.string() + "-wal");
  try {
    auto connection = writer_present
                          ? std::make_unique<SqliteConnection>(file, /*read_only=*/true)
                          : std::make_unique<SqliteConnection>(file, SqliteConnection::Immutable{});
    connection->scalar_int("PRAGMA user_version");  // SQLite reads the file only when asked
    return connection;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(with_rebuild_hint(file, e.what()));
  }
}

std::unique_ptr<SqliteConnection> open_results_for_reading(const fs::path& store_dir) {
  const fs::path file = store_dir / "results.sqlite";
  if (!fs::exists(file)) open_workspace(store_dir);  // rebuilds it, then closes it
  return open_untouched(file);
}

}  // namespace ppipe::pipeline
