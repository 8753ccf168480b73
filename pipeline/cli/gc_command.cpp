// `ppipe gc`: remove store objects that no campaign references.
//
// Referenced are the objects that any scene recorded in the database uses
// (active or not: the scenes of an earlier recipe under a campaign's name
// keep theirs) and that any campaign manifest names. What is left is what a
// changed parameter superseded. gc lists it by stage with sizes and removes
// it only with --yes, or after a "y" on a terminal.
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <map>
#include <set>

#include "pipeline/campaign_manifest.h"
#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/read_only_database.h"
#include "pipeline/slurm/slurm_job_record.h"
#include "pipeline/workspace.h"
#include "store/file_lock.h"

namespace fs = std::filesystem;

namespace ppipe::cli {

namespace {

struct GcArguments {
  std::string store;
  bool dry_run = false;
  bool yes = false;
};

struct Garbage {
  std::string key, stage;
  std::uintmax_t bytes = 0;
};

// The stage that made each object, from the database's index of objects.
std::map<std::string, std::string> stages_of_objects(pipeline::SqliteConnection& database) {
  std::map<std::string, std::string> stages;
  auto query = database.prepare("SELECT key, stage FROM objects");
  while (query.step()) stages[query.column_text(0)] = query.column_text(1);
  return stages;
}

void print_garbage(const std::vector<Garbage>& garbage) {
  std::map<std::string, std::pair<std::size_t, std::uintmax_t>> by_stage;
  for (const auto& g : garbage) {
    std::printf("  %-14s %s  %8.2f MB\n", g.stage.c_str(), g.key.c_str(),
                static_cast<double>(g.bytes) / 1e6);
    auto& total = by_stage[g.stage];
    ++total.first;
    total.second += g.bytes;
  }
  for (const auto& [stage, total] : by_stage) {
    std::printf("%s: %zu objects, %.1f MB\n", stage.c_str(), total.first,
                static_cast<double>(total.second) / 1e6);
  }
}

// Staging folders gc may discard: of keys nobody references, and without a
// Slurm job record (a job may still run in one after its orchestrator was
// killed; the record is what a rerun re-attaches by).
std::vector<std::string> collectable_staging(const store::ContentStore& store,
                                             const std::set<std::string>& referenced) {
  std::vector<std::string> keys;
  for (const auto& key : store.list_staging()) {
    if (referenced.count(key)) continue;
    if (fs::exists(store.staging_dir(key) / pipeline::kSlurmRecordFile)) continue;
    keys.push_back(key);
  }
  return keys;
}

bool confirmed(std::size_t count, std::uintmax_t bytes) {
  std::printf("remove these %zu objects (%.1f MB)? [y/N] ", count,
              static_cast<double>(bytes) / 1e6);
  std::fflush(stdout);
  std::string answer;
  std::getline(std::cin, answer);
  return answer == "y" || answer == "Y" || answer == "yes";
}

std::uintmax_t folder_bytes(const fs::path& dir) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) bytes += entry.file_size();
  }
  return bytes;
}

int collect_garbage(const GcArguments& given) {
  GcArguments args = given;
  args.store = locate_store(given.store, "", StoreNeed::Existing).string();
  // Every `ppipe run` holds this lock shared for its whole life: an object
  // no campaign references yet may be one a running campaign is about to
  // use, so nothing is collected while any runs. Taken before the database
  // is opened, which may rebuild it.
  store::FileLock store_lock =
      store::FileLock::try_acquire(store::ContentStore::store_lock_file(args.store));
  if (!store_lock.locked()) {
    throw std::runtime_error("a campaign is running on this store (" + args.store +
                             "); nothing was removed, run gc when it has finished");
  }
  // A dry run only looks: the database is opened read-only. A real gc
  // opens it for writing (it forgets the objects it removes).
  pipeline::Workspace workspace;
  std::unique_ptr<pipeline::SqliteConnection> read_only;
  if (args.dry_run) {
    read_only = pipeline::open_results_for_reading(args.store);
    workspace.store = std::make_unique<store::ContentStore>(args.store);
  } else {
    workspace = pipeline::open_workspace(args.store);
  }
  pipeline::SqliteConnection& database =
      args.dry_run ? *read_only : workspace.database->connection();
  // What the manifests name counts too, and a manifest that cannot be read
  // stops gc: the database may lack campaigns (a rebuild leaves out a
  // damaged manifest), and what a damaged manifest references is unknown.
  std::set<std::string> referenced;
  try {
    referenced = pipeline::keys_named_by_manifests(*workspace.store);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) +
                             "; nothing was removed (repair the manifest, or delete it to give "
                             "up that campaign's results)");
  }
  for (const auto& key : pipeline::referenced_keys(database)) referenced.insert(key);
  const auto stages = stages_of_objects(database);
  std::vector<Garbage> garbage;
  std::uintmax_t bytes = 0;
  for (const auto& key : workspace.store->list_objects()) {
    if (referenced.count(key)) continue;
    const auto stage = stages.find(key);
    garbage.push_back({key, stage == stages.end() ? std::string("(unindexed)") : stage->second,
                       folder_bytes(workspace.store->object_dir(key))});
    bytes += garbage.back().bytes;
  }
  if (!garbage.empty()) print_garbage(garbage);
  if (args.dry_run) {
    std::printf("would remove %zu unreferenced objects (%.1f MB)\n", garbage.size(),
                static_cast<double>(bytes) / 1e6);
    for (const auto& key : collectable_staging(*workspace.store, referenced)) {
      std::printf("would remove staging %s\n", key.c_str());
    }
    return kExitOk;
  }
  if (!garbage.empty() && !args.yes) {
    if (!::isatty(STDIN_FILENO)) {
      std::fprintf(stderr,
                   "ppipe gc: nothing was removed; run it with --yes to remove these %zu "
                   "objects, or on a terminal to be asked\n",
                   garbage.size());
      return kExitBadInput;
    }
    if (!confirmed(garbage.size(), bytes)) {
      std::printf("nothing was removed\n");
      return kExitOk;
    }
  }
  std::size_t removed = 0;
  bytes = 0;
  for (const auto& g : garbage) {
    // A run in progress may be about to use it; leave objects it holds.
    store::FileLock lock = store::FileLock::try_acquire(workspace.store->lock_file(g.key));
    if (!lock.locked()) continue;
    workspace.store->remove_object(g.key);
    auto forget = database.prepare("DELETE FROM objects WHERE key = ?1");
    forget.bind(1, g.key);
    forget.step();
    ++removed;
    bytes += g.bytes;
  }
  // Staging folders of keys nobody wants any more (and nobody holds).
  for (const auto& key : collectable_staging(*workspace.store, referenced)) {
    store::FileLock lock = store::FileLock::try_acquire(workspace.store->lock_file(key));
    if (!lock.locked()) continue;
    workspace.store->discard_staging(key);
  }
  std::printf("removed %zu unreferenced objects (%.1f MB)\n", removed,
              static_cast<double>(bytes) / 1e6);
  return kExitOk;
}

}  // namespace

void add_gc_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GcArguments>();
  CLI::App* command = app.add_subcommand("gc", "Remove store objects that no campaign references");
  command->add_option("--store", args->store,
                      "the store folder (default: $PPIPE_STORE, else the nearest .ppipe at or "
                      "above the current folder)");
  command->add_flag("--dry-run", args->dry_run, "only list what would be removed");
  command->add_flag("-y,--yes", args->yes, "remove without asking");
  command->callback([args, &exit_code] {
    make_absolute(args->store);
    exit_code = guarded("gc", [&] { return collect_garbage(*args); });
  });
}

}  // namespace ppipe::cli
