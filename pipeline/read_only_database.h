// Opening the results database for a command that only looks (status,
// explain, query, report): no row is written and no file is created
// beside the database.
#pragma once

#include <filesystem>
#include <memory>

#include "pipeline/sqlite_connection.h"

namespace ppipe::pipeline {

// Opens `file` read-only. Without a -wal file beside it (no writer has it
// open) it is opened immutable, which creates no -wal or -shm file; with
// one, read-only (a writer is at work, and its lock must be honoured).
// A damaged file throws with the hint that deleting it rebuilds it.
std::unique_ptr<SqliteConnection> open_untouched(const std::filesystem::path& file);

// The database of the store at `store_dir`, opened as above. A store
// without one (deleted by hand) has it rebuilt from the store first: the
// database is an index of the store, and every command rebuilds it.
std::unique_ptr<SqliteConnection> open_results_for_reading(const std::filesystem::path& store_dir);

}  // namespace ppipe::pipeline
