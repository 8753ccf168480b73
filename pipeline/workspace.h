// A store and its database, opened together: a missing (or outdated)
// database is rebuilt from the store before anything else happens. A
// campaign whose manifest is damaged is left out of the rebuild with a
// warning on stderr naming the file.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/results_database.h"
#include "store/content_store.h"

namespace ppipe::pipeline {

struct Workspace {
  std::unique_ptr<store::ContentStore> store;
  std::unique_ptr<ResultsDatabase> database;
  std::size_t rebuilt_campaigns = 0;
  std::vector<std::string> rebuild_problems;  // one line per campaign left out, also on stderr
};

Workspace open_workspace(const std::filesystem::path& store_dir);

}  // namespace ppipe::pipeline
