// Finding the store (docs/cli.md, "Finding the store"): --store, else
// PPIPE_STORE, else .ppipe beside the recipe, else the nearest .ppipe at or
// above the current folder; and the commands that only look create none.
#include <gtest/gtest.h>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

bool store_above(const fs::path& dir) {
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p / ".ppipe")) return true;
    if (p == p.root_path()) break;
  }
  return false;
}

TEST(StoreLocation, QueryFindsTheNearestStoreAboveTheCurrentFolder) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  fs::create_directories(dir / "a" / "b");
  ProcessSetup below;
  below.working_dir = dir / "a" / "b";
  const auto query = ppipe({"query", "--csv", "SELECT COUNT(*) AS n FROM scenes"}, below);
  EXPECT_EQ(query.exit_code, 0) << query.err;
  EXPECT_EQ(query.out, "n\n2\n");  // the store's line is on stderr, not in the CSV
  EXPECT_EQ(query.err, "ppipe: store " + (dir / ".ppipe").string() + "\n");
  const auto gc = ppipe({"gc", "--dry-run"}, below);
  EXPECT_EQ(gc.exit_code, 0) << gc.err;
  EXPECT_NE(gc.out.find("would remove 0 unreferenced objects"), std::string::npos) << gc.out;
  EXPECT_NE(gc.err.find("ppipe: store " + (dir / ".ppipe").string()), std::string::npos);
  // --store is said by the user: no line about it.
  const auto given = ppipe({"query", "--store", (dir / ".ppipe").string(), "SELECT 1"});
  EXPECT_EQ(given.err, "");
}

TEST(StoreLocation, PpipeStoreWinsOverTheRecipesFolderAndLosesToStoreOption) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  const fs::path elsewhere = dir / "elsewhere";
  ProcessSetup with_variable;
  with_variable.set = {{"PPIPE_STORE", elsewhere.string()}};
  const auto run = ppipe({"run", recipe.string()}, with_variable);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("ppipe: store " + elsewhere.string()), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(elsewhere / "FORMAT"));
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
  EXPECT_EQ(ppipe({"status", recipe.string()}, with_variable).exit_code, 0);
  const auto query = ppipe({"query", "--csv", "SELECT COUNT(*) AS n FROM scenes"}, with_variable);
  EXPECT_EQ(query.out, "n\n2\n") << query.err;
  // --store wins: there is no store at the folder it names.
  const auto status =
      ppipe({"status", recipe.string(), "--store", (dir / ".ppipe").string()}, with_variable);
  EXPECT_EQ(status.exit_code, 2);
  EXPECT_NE(status.err.find("no store at " + (dir / ".ppipe").string()), std::string::npos)
      << status.err;
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

// Without a store, every command that only looks says so (exit 2) and
// creates nothing.
TEST(StoreLocation, CommandsThatOnlyLookCreateNoStore) {
  TempDir dir;
  if (store_above(dir.path())) GTEST_SKIP() << "a .ppipe above " << dir.path();
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ProcessSetup here;
  here.working_dir = dir.path();
  const std::vector<std::vector<std::string>> commands = {
      {"status", recipe.string()},
      {"status", recipe.string(), "--json"},
      {"explain", recipe.string()},
      {"query", "SELECT 1"},
      {"gc", "--dry-run"},
      {"gc", "--yes"},
      {"export", "1", "--stage", "place"},
      {"report", recipe.string(), "-o", (dir / "report").string()},
  };
  for (const auto& command : commands) {
    const auto result = ppipe(command, here);
    EXPECT_EQ(result.exit_code, 2) << command[0] << ": " << result.err;
    EXPECT_NE(result.err.find("no store"), std::string::npos) << command[0] << ": " << result.err;
    EXPECT_EQ(result.out, "") << command[0];
  }
  const auto dry = ppipe({"run", recipe.string(), "--dry-run"}, here);
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.err.find("no store at " + (dir / ".ppipe").string() + " yet"), std::string::npos)
      << dry.err;
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
  EXPECT_FALSE(fs::exists(dir / "report"));
}

// A store with a failure in it, and every looking command with every new
// flag: not one byte of the store changes.
TEST(StoreLocation, CommandsThatOnlyLookWriteNothing) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100, "0.6"));  // place fails
  ASSERT_EQ(ppipe({"run", recipe.string(), "-k"}).exit_code, 1);
  const fs::path store = dir / ".ppipe";
  std::ofstream(dir / "q.sql") << "SELECT scene_id, stage, status FROM stage_runs ORDER BY 1, 2";
  const auto before = snapshot(store);
  const std::vector<std::vector<std::string>> commands = {
      {"status", recipe.string()},
      {"status", recipe.string(), "--scenes"},
      {"status", recipe.string(), "--failed"},
      {"status", recipe.string(), "--scenes", "--failed"},
      {"status", recipe.string(), "--json"},
      {"explain", recipe.string()},
      {"explain", recipe.string(), "--all", "--stage", "placement"},
      {"query", "--store", store.string(), "--json", "-f", (dir / "q.sql").string()},
      {"query", "--store", store.string(), "SELECT COUNT(*) FROM results"},
      {"run", recipe.string(), "--dry-run"},
      {"gc", "--store", store.string(), "--dry-run"},
  };
  for (const auto& command : commands) {
    const auto result = ppipe(command);
    EXPECT_LE(result.exit_code, 1) << command[0] << ": " << result.err;
    EXPECT_EQ(snapshot(store), before) << command[0] << " " << command.back() << " wrote";
  }
}

}  // namespace
}  // namespace ppipe::testing
