// A campaign name belongs to the recipe file that ran it, gc asks before it
// removes anything and keeps what any recorded scene uses, and a failure's
// record outlives a rerun that does not reach it (docs/cli.md).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

// Every regular file below `root` by its bytes.
std::map<std::string, std::string> file_bytes(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files[fs::relative(entry.path(), root).string()] =
        std::string(std::istreambuf_iterator<char>(in), {});
  }
  return files;
}

// A copy of a recipe with one parameter changed, under the same campaign
// name, took the campaign over and on the next gc cost the original its
// objects. Now the copy is refused (nothing written), and with --replace it
// takes over while the original's scenes keep their objects through gc.
TEST(CampaignOwner, AnotherRecipeFileUnderAUsedNameIsRefused) {
  TempDir dir;
  const auto original = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", original.string()}).exit_code, 0);
  const fs::path store = dir / ".ppipe";
  const auto copy = write_recipe(dir, small_recipe(1, 100, "0.1"), "copy.yaml");
  const auto before = file_bytes(store);

  for (const bool dry : {false, true}) {
    std::vector<std::string> args = {"run", copy.string()};
    if (dry) args.push_back("--dry-run");
    const auto refused = ppipe(args);
    EXPECT_EQ(refused.exit_code, 2) << refused.out << refused.err;
    EXPECT_NE(refused.err.find("campaign 'scenario'"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find(original.string()), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find(copy.string()), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("--replace"), std::string::npos) << refused.err;
    EXPECT_EQ(file_bytes(store), before) << (dry ? "--dry-run" : "run");
  }

  const std::size_t original_objects = object_count(store);  // 4 sample + place
  ASSERT_EQ(ppipe({"run", copy.string(), "--replace"}).exit_code, 0);
  const std::size_t both = object_count(store);
  EXPECT_EQ(both, original_objects + 2);  // the copy's two new place objects
  // The original's scenes are inactive now, yet they keep their objects.
  const auto gc = ppipe({"gc", "--store", store.string(), "--yes"});
  EXPECT_EQ(gc.exit_code, 0) << gc.err;
  EXPECT_NE(gc.out.find("removed 0 unreferenced objects"), std::string::npos) << gc.out;
  EXPECT_EQ(object_count(store), both);
  // Handing the name back computes nothing: the original's results are there.
  const auto back = ppipe({"run", original.string(), "--replace"});
  EXPECT_EQ(back.exit_code, 0) << back.err;
  EXPECT_EQ(stages_ran(back.out), 0) << back.out;
}

// The same file, edited, is the same campaign: no --replace needed.
TEST(CampaignOwner, AnEditedRecipeKeepsItsCampaign) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  write_recipe(dir, small_recipe(1, 100, "0.1"));
  const auto edited = ppipe({"run", recipe.string()});
  EXPECT_EQ(edited.exit_code, 0) << edited.err;
  EXPECT_EQ(stages_ran(edited.out), 2) << edited.out;  // the two place stages
}

// Without --yes and without a terminal, gc lists what it would remove, by
// stage with sizes, and removes nothing.
TEST(GcConfirmation, NothingIsRemovedWithoutYes) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  write_recipe(dir, small_recipe(1, 100, "0.1"));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);  // two place objects superseded
  const fs::path store = dir / ".ppipe";
  const std::size_t objects = object_count(store);
  const auto asked = ppipe({"gc", "--store", store.string()});
  EXPECT_EQ(asked.exit_code, 2) << asked.out << asked.err;
  EXPECT_NE(asked.err.find("nothing was removed; run it with --yes"), std::string::npos)
      << asked.err;
  EXPECT_NE(asked.out.find("place: 2 objects"), std::string::npos) << asked.out;
  EXPECT_EQ(object_count(store), objects);
  const auto yes = ppipe({"gc", "--store", store.string(), "--yes"});
  EXPECT_EQ(yes.exit_code, 0) << yes.err;
  EXPECT_NE(yes.out.find("removed 2 unreferenced objects"), std::string::npos) << yes.out;
  EXPECT_EQ(object_count(store), objects - 2);
}

// A staging folder with a Slurm job record may have a job still running in
// it after its orchestrator was killed: gc keeps it; an unreferenced one
// without a record goes.
TEST(GcConfirmation, StagingWithASlurmRecordIsKept) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path store = dir / ".ppipe";
  const fs::path with_record = store / "staging" / "0123456789abcdef0123456789abcdef";
  const fs::path without = store / "staging" / "fedcba9876543210fedcba9876543210";
  fs::create_directories(with_record);
  fs::create_directories(without);
  std::ofstream(with_record / "slurm-job.json") << "{}";
  const auto gc = ppipe({"gc", "--store", store.string(), "--yes"});
  EXPECT_EQ(gc.exit_code, 0) << gc.err;
  EXPECT_TRUE(fs::exists(with_record / "slurm-job.json"));
  EXPECT_FALSE(fs::exists(without));
}

}  // namespace
}  // namespace ppipe::testing
