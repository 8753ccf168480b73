// What `gc`, a dry run and a run leave of a store that is damaged, in use,
// or has links planted in it: nothing is lost that a campaign needs, and
// nothing outside the store is written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <map>
#include <thread>

#include "store/file_lock.h"
#include "tests/scenario/scenario_support.h"
#include "tests/support/skip_policy.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

fs::path only_manifest(const fs::path& store) {
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(store / "campaigns")) files.push_back(f.path());
  if (files.size() != 1) throw std::runtime_error("expected one campaign manifest");
  return files[0];
}

// The database gone and the one manifest truncated: the rebuilt database
// knows no campaign, so every object looked unreferenced, and gc removed
// them all and exited 0.
TEST(StoreSafety, GcRefusesWhenAManifestIsDamaged) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(2, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path store = dir / ".ppipe";
  const std::size_t objects = object_count(store);
  ASSERT_EQ(objects, 8u);  // sample and place for 2 points x 2 replicates
  for (const char* f : {"results.sqlite", "results.sqlite-wal", "results.sqlite-shm"}) {
    fs::remove(store / f);
  }
  const fs::path manifest = only_manifest(store);
  fs::resize_file(manifest, 100);

  const auto gc = ppipe({"gc", "--store", store.string(), "--yes"});
  EXPECT_EQ(gc.exit_code, 3) << gc.out << gc.err;
  EXPECT_NE(gc.err.find("damaged campaign manifest " + manifest.string()), std::string::npos)
      << gc.err;
  EXPECT_NE(gc.err.find("nothing was removed"), std::string::npos) << gc.err;
  EXPECT_EQ(gc.out.find("removed"), std::string::npos) << gc.out;
  EXPECT_EQ(object_count(store), objects);
  const auto dry = ppipe({"gc", "--store", store.string(), "--dry-run"});
  EXPECT_EQ(dry.exit_code, 3);
  EXPECT_EQ(object_count(store), objects);
}

// The rebuild goes on without the damaged campaign, and says which file it
// left out.
TEST(StoreSafety, RebuildNamesTheDamagedManifest) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path store = dir / ".ppipe";
  for (const char* f : {"results.sqlite", "results.sqlite-wal", "results.sqlite-shm"}) {
    fs::remove(store / f);
  }
  const fs::path manifest = only_manifest(store);
  fs::resize_file(manifest, 100);
  const auto query = ppipe({"query", "--store", store.string(), "--csv",
                            "SELECT COUNT(*) AS n FROM campaigns"});
  EXPECT_EQ(query.exit_code, 0) << query.err;
  EXPECT_EQ(query.out, "n\n0\n");
  EXPECT_NE(query.err.find("warning: the database was rebuilt without a campaign: damaged "
                           "campaign manifest " +
                           manifest.string()),
            std::string::npos)
      << query.err;
}

// Every `ppipe run` holds the store lock shared; here the test holds it.
TEST(StoreSafety, GcRefusesWhileTheStoreLockIsHeldShared) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  write_recipe(dir, small_recipe(1, 100, "0.1"));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);  // two place objects superseded
  const fs::path store = dir / ".ppipe";
  const std::size_t objects = object_count(store);
  {
    const auto held = store::FileLock::acquire_shared(store / "locks" / "store.lock");
    ASSERT_TRUE(held.locked());
    const auto gc = ppipe({"gc", "--store", store.string(), "--yes"});
    EXPECT_EQ(gc.exit_code, 3);
    EXPECT_NE(gc.err.find("a campaign is running on this store"), std::string::npos) << gc.err;
    EXPECT_EQ(object_count(store), objects);
  }
  const auto gc = ppipe({"gc", "--store", store.string(), "--yes"});
  EXPECT_EQ(gc.exit_code, 0) << gc.err;
  EXPECT_NE(gc.out.find("removed 2 unreferenced objects"), std::string::npos) << gc.out;
}

// A real run: while it computes, gc removes nothing and says why.
TEST(StoreSafety, GcRefusesWhileACampaignRuns) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(4, 20000));  // 16 stages, seconds
  const fs::path store = dir / ".ppipe";
  const pid_t pid =
      start_process({kPpipe, "run", "-j", "1", recipe.string()}, dir / "out", dir / "err");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool running = false;
  while (!running && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::error_code ec;
    running = fs::exists(store / "staging", ec) && !fs::is_empty(store / "staging", ec);
  }
  ASSERT_TRUE(running) << "the campaign never started a stage";
  const auto gc = ppipe({"gc", "--store", store.string(), "--yes"});
  int status = 0;
  const bool still_running = ::waitpid(pid, &status, WNOHANG) == 0;
  const auto run = wait_process(pid, dir / "out", dir / "err");
  ASSERT_TRUE(still_running) << "the campaign ended before gc ran; make it larger";
  EXPECT_EQ(gc.exit_code, 3) << gc.out;
  EXPECT_NE(gc.err.find("a campaign is running on this store"), std::string::npos) << gc.err;
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(object_count(store), 16u);
}

// A dry run of an edited recipe used to record the edited plan: gc then
// took the original results for garbage.
TEST(StoreSafety, DryRunThenGcKeepsTheOriginalResults) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(2, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path store = dir / ".ppipe";
  const std::string results = all_results(store);
  const std::size_t objects = object_count(store);
  ASSERT_NE(results.find("n_total"), std::string::npos);

  write_recipe(dir, small_recipe(2, 100, "0.1"));
  const auto before = snapshot(store);
  const auto dry = ppipe({"run", recipe.string(), "--dry-run"});
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.out.find("scenario: 4 scenes, 8 stages: 4 cached, 4 to run"), std::string::npos)
      << dry.out;
  EXPECT_NE(dry.out.find("would run: place ("), std::string::npos) << dry.out;
  EXPECT_EQ(snapshot(store), before);  // not one byte written

  const auto gc = ppipe({"gc", "--store", store.string(), "--yes"});
  EXPECT_EQ(gc.exit_code, 0) << gc.err;
  EXPECT_NE(gc.out.find("removed 0 unreferenced objects"), std::string::npos) << gc.out;
  write_recipe(dir, small_recipe(2, 100));
  EXPECT_EQ(all_results(store), results);
  EXPECT_EQ(object_count(store), objects);
  EXPECT_EQ(stages_ran(ppipe({"run", recipe.string()}).out), 0);
}

TEST(StoreSafety, DryRunCreatesNoStore) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  const auto dry = ppipe({"run", recipe.string(), "--dry-run"});
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.out.find("scenario: 2 scenes, 4 stages: 0 cached, 4 to run"), std::string::npos)
      << dry.out;
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

// logs/ppipe.log planted as a link to a file elsewhere: the run must not
// append its log there.
TEST(StoreSafety, RunLogThatIsALinkIsNotWrittenThrough) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path store = dir / ".ppipe";
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::remove(store / "logs" / "ppipe.log");
  fs::create_symlink(victim, store / "logs" / "ppipe.log");
  write_recipe(dir, small_recipe(1, 100, "0.1"));  // something to run
  const auto run = ppipe({"run", recipe.string()});
  EXPECT_EQ(text_of(victim), "precious\n");
  EXPECT_EQ(run.exit_code, 3) << run.out << run.err;
  EXPECT_NE(run.err.find((store / "logs" / "ppipe.log").string() + ": it is a symbolic link"),
            std::string::npos)
      << run.err;
}

// staging/<key> planted as a link to a folder elsewhere: that stage fails
// and names the folder; nothing is written through the link.
TEST(StoreSafety, StagingFolderThatIsALinkFailsThatStageOnly) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path store = dir / ".ppipe";
  const auto keys = ppipe({"query", "--store", store.string(), "--csv",
                           "SELECT key FROM scene_stages WHERE scene_id = 1 AND stage = 'place'"});
  const std::string key = keys.out.substr(keys.out.find('\n') + 1, 32);
  ASSERT_EQ(key.size(), 32u) << keys.out;
  fs::remove_all(store / "objects" / key.substr(0, 2) / key);  // to be computed again
  const fs::path elsewhere = dir / "elsewhere";
  fs::create_directories(elsewhere / "out");
  std::ofstream(elsewhere / "out" / "keep.txt") << "precious\n";
  fs::create_directory_symlink(elsewhere, store / "staging" / key);
  const auto before = snapshot(elsewhere);
  const auto run = ppipe({"run", recipe.string()});
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE((run.out + run.err).find("FAILED: place scene 1"), std::string::npos) << run.out;
  EXPECT_NE((run.out + run.err).find("symbolic link"), std::string::npos) << run.out;
  EXPECT_EQ(snapshot(elsewhere), before);
}

// A file put in place of the pinned driver is replaced by a good copy on
// the next run, before any stage could start it.
TEST(StoreSafety, NextRunRepinsAGoodDriver) {
  const fs::path built = fs::path(kPpipe).parent_path() / "ppipe-lammps";
  if (!fs::exists(built)) PPIPE_SKIP_OR_FAIL("no ppipe-lammps built beside ppipe");
  TempDir dir;
  std::string text = small_recipe(1, 100);
  const auto recipe = write_recipe(dir, text);
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path bin = dir / ".ppipe" / "bin";
  std::vector<fs::path> pinned;
  for (const auto& f : fs::directory_iterator(bin)) pinned.push_back(f.path());
  ASSERT_EQ(pinned.size(), 1u);
  const std::string good = text_of(built);
  EXPECT_EQ(text_of(pinned[0]), good);
  fs::remove(pinned[0]);
  std::ofstream(pinned[0]) << "#!/bin/sh\ntouch " << (dir / "marker").string() << "\n";
  fs::permissions(pinned[0], fs::perms::owner_all);
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  EXPECT_EQ(text_of(pinned[0]), good);
  EXPECT_FALSE(fs::exists(dir / "marker"));
}

}  // namespace
}  // namespace ppipe::testing
