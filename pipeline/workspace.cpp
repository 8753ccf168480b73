#include "pipeline/workspace.h"

#include <cstdio>

#include "pipeline/campaign_manifest.h"

namespace fs = std::filesystem;

namespace ppipe::pipeline {

Workspace open_workspace(const fs::path& store_dir) {
  Workspace workspace;
  workspace.store = std::make_unique<store::ContentStore>(store_dir);
  workspace.database = std::make_unique<ResultsDatabase>(workspace.store->database_path(),
                                                         stages::default_registry());
  if (workspace.database->created()) {
    std::vector<std::string> problems;
    workspace.rebuilt_campaigns =
        rebuild_database(*workspace.store, *workspace.database, &problems);
    // Not silent: the campaigns left out are missing from every answer the
    // database gives until their manifest is repaired.
    for (const auto& problem : problems) {
      std::fprintf(stderr, "ppipe: warning: the database was rebuilt without a campaign: %s\n",
                   problem.c_str());
    }
    workspace.rebuild_problems = std::move(problems);
  }
  return workspace;
}

}  // namespace ppipe::pipeline
