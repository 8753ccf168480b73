// `ppipe gc`: remove store objects that no campaign references.
#include <fmt/format.h>

#include <set>

#include "pipeline/campaign_manifest.h"
#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/workspace.h"
#include "store/file_lock.h"

namespace fs = std::filesystem;

namespace ppipe::cli {

namespace {

struct GcArguments {
  std::string store = ".ppipe";
  bool dry_run = false;
};

std::uintmax_t folder_bytes(const fs::path& dir) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) bytes += entry.file_size();
  }
  return bytes;
}

int collect_garbage(const GcArguments& args) {
  if (!fs::exists(fs::path(args.store) / "FORMAT")) {
    throw std::invalid_argument("no store at " + args.store + " (use --store DIR)");
  }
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
  auto workspace = pipeline::open_workspace(args.store);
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
  for (const auto& key : workspace.database->referenced_keys()) referenced.insert(key);
  std::size_t removed = 0;
  std::uintmax_t bytes = 0;
  for (const auto& key : workspace.store->list_objects()) {
    if (referenced.count(key)) continue;
    // A run in progress may be about to use it; leave objects it holds.
    store::FileLock lock = store::FileLock::try_acquire(workspace.store->lock_file(key));
    if (!lock.locked()) continue;
    bytes += folder_bytes(workspace.store->object_dir(key));
    ++removed;
    if (args.dry_run) {
      std::printf("would remove %s\n", key.c_str());
    } else {
      workspace.store->remove_object(key);
      auto forget = workspace.database->connection().prepare(
          "DELETE FROM objects WHERE key = ?1");
      forget.bind(1, key);
      forget.step();
    }
  }
  // Staging folders of keys nobody wants any more (and nobody holds).
  for (const auto& key : workspace.store->list_staging()) {
    if (referenced.count(key)) continue;
    store::FileLock lock = store::FileLock::try_acquire(workspace.store->lock_file(key));
    if (!lock.locked()) continue;
    if (args.dry_run) {
      std::printf("would remove staging %s\n", key.c_str());
    } else {
      workspace.store->discard_staging(key);
    }
  }
  std::printf("%s %zu unreferenced objects (%.1f MB)\n", args.dry_run ? "would remove" : "removed",
              removed, static_cast<double>(bytes) / 1e6);
  return kExitOk;
}

}  // namespace

void add_gc_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GcArguments>();
  CLI::App* command = app.add_subcommand("gc", "Remove store objects that no campaign references");
  command->add_option("--store", args->store, "the store folder")->capture_default_str();
  command->add_flag("--dry-run", args->dry_run, "only list what would be removed");
  command->callback([args, &exit_code] {
    make_absolute(args->store);
    exit_code = guarded("gc", [&] { return collect_garbage(*args); });
  });
}

}  // namespace ppipe::cli
