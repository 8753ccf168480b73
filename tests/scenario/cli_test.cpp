// The subcommands through the real binary: exit codes, messages, and what
// they leave in the store.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "tests/scenario/scenario_support.h"
#include "tests/support/skip_policy.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

TEST(Cli, BadRecipeExitsTwoWithOneLineAndTouchesNothing) {
  TempDir dir;
  std::string text = small_recipe(1, 100);
  text.replace(text.find("phi0: 0.05"), 10, "phi0: -0.05");
  const auto recipe = write_recipe(dir, text);
  const auto result = ppipe({"run", recipe.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, recipe.string() + ":7:19: placement.phi0 must be > 0 and <= 0.6 (got -0.05)\n");
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

TEST(Cli, BadRecipeLeavesAnExistingStoreAsItWas) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const std::string before = all_results(dir / ".ppipe");
  write_recipe(dir, small_recipe(1, 100) + "unknown_key: 1\n");
  const auto result = ppipe({"run", recipe.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find(":13:1: unknown key 'unknown_key'"), std::string::npos) << result.err;
  EXPECT_EQ(all_results(dir / ".ppipe"), before);
}

TEST(Cli, UnknownOptionIsBadInput) {
  EXPECT_EQ(ppipe({"run", "--no-such-option", "x.yaml"}).exit_code, 2);
  EXPECT_EQ(ppipe({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(ppipe({"--help"}).exit_code, 0);
}

TEST(Cli, SchemaPrintsTheParameterAndTableReferences) {
  const auto read = [](const std::string& doc) {
    std::ifstream in(std::string(PPIPE_SOURCE_DIR) + "/docs/" + doc);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto parameters = ppipe({"schema"});
  EXPECT_EQ(parameters.exit_code, 0);
  EXPECT_EQ(parameters.out, read("recipe-parameters.md"));
  const auto tables = ppipe({"schema", "--tables"});
  EXPECT_EQ(tables.exit_code, 0);
  EXPECT_EQ(tables.out, read("database-tables.md"));
  EXPECT_NE(tables.out.find("## `variability` (stage `variability`)"), std::string::npos);
}

TEST(Cli, QueryPrintsTablesAndRefusesWrites) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const std::string store = (dir / ".ppipe").string();
  const auto table = ppipe({"query", "--store", store,
                            "SELECT scene_id, value FROM results WHERE stage = 'place' AND "
                            "name = 'n_total' ORDER BY scene_id"});
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_EQ(table.out, "scene_id  value\n--------  -----\n       1    100\n       2    100\n(2 rows)\n");
  const auto json = ppipe({"query", "--store", store, "--json",
                           "SELECT COUNT(*) AS n FROM scenes"});
  EXPECT_EQ(json.out, "[\n {\n  \"n\": 2\n }\n]\n");
  for (const char* sql : {"DELETE FROM scenes", "DROP TABLE scenes",
                          "INSERT INTO campaigns(name) VALUES('x')", "SELECT 1; DELETE FROM scenes"}) {
    const auto refused = ppipe({"query", "--store", store, sql});
    EXPECT_EQ(refused.exit_code, 2) << sql;
  }
  EXPECT_EQ(ppipe({"query", "--store", store, "--csv", "SELECT COUNT(*) FROM scenes"}).out,
            "COUNT(*)\n2\n");
  EXPECT_EQ(ppipe({"query", "--store", store, "SELECT * FROM no_such_table"}).exit_code, 2);
}

TEST(Cli, ExplainNamesTheChangedParameter) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  write_recipe(dir, small_recipe(1, 100, "0.1"));
  const auto explained = ppipe({"explain", recipe.string(), "--scene", "1", "--all"});
  ASSERT_EQ(explained.exit_code, 0) << explained.err;
  EXPECT_NE(explained.out.find("sample scene 1: up to date"), std::string::npos) << explained.out;
  EXPECT_NE(explained.out.find("place scene 1: will run:\n    placement.phi0: 0.05 -> 0.1\n"),
            std::string::npos) << explained.out;
}

TEST(Cli, StatusCountsDoneAndPending) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  write_recipe(dir, small_recipe(2, 100));  // one more replicate per point
  const auto status = ppipe({"status", recipe.string()});
  ASSERT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("sample       2       0       0        0        2"), std::string::npos)
      << status.out;
  EXPECT_NE(status.out.find("campaign     4       0       0        0        4"), std::string::npos)
      << status.out;
}

// A placement that cannot be done (phi0 = 0.6 for this blend) fails fast:
// status says so in its exit code, as run does.
TEST(Cli, StatusExitsOneWhenAStageFailed) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100, "0.6"));
  ASSERT_EQ(ppipe({"run", recipe.string(), "-k"}).exit_code, 1);
  const auto failed = ppipe({"status", recipe.string()});
  EXPECT_EQ(failed.exit_code, 1) << failed.out << failed.err;
  EXPECT_NE(failed.out.find("place        0       0       2"), std::string::npos) << failed.out;
  write_recipe(dir, small_recipe(1, 100));  // a placement that works
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  EXPECT_EQ(ppipe({"status", recipe.string()}).exit_code, 0);
}

TEST(Cli, MissingDatabaseIsRebuiltFromTheStore) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(2, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const std::string before = all_results(dir / ".ppipe");
  for (const char* f : {"results.sqlite", "results.sqlite-wal", "results.sqlite-shm"}) {
    fs::remove(dir / ".ppipe" / f);
  }
  EXPECT_EQ(all_results(dir / ".ppipe"), before);
  EXPECT_EQ(stages_ran(ppipe({"run", recipe.string()}).out), 0);
}

TEST(Cli, GcRemovesWhatNoCampaignReferences) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  write_recipe(dir, small_recipe(1, 100, "0.1"));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);  // two new place objects
  const std::string store = (dir / ".ppipe").string();
  const auto dry = ppipe({"gc", "--store", store, "--dry-run"});
  EXPECT_NE(dry.out.find("would remove 2 unreferenced objects"), std::string::npos) << dry.out;
  const auto gc = ppipe({"gc", "--store", store, "--yes"});
  EXPECT_NE(gc.out.find("removed 2 unreferenced objects"), std::string::npos) << gc.out;
  EXPECT_EQ(stages_ran(ppipe({"run", recipe.string()}).out), 0);  // nothing needed was lost
}

TEST(Cli, ExportedDataFileIsReadByLammps) {
  if (!fs::exists("/usr/bin/lmp")) PPIPE_SKIP_OR_FAIL("no /usr/bin/lmp (Debian package lammps)");
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 150));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const auto data = dir / "scene.data";
  const auto exported = ppipe({"export", "1", "--stage", "place", "--store",
                               (dir / ".ppipe").string(), "-o", data.string()});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  std::ofstream(dir / "in.check") << "atom_style sphere\nboundary p p p\nread_data " << data.string()
                                  << "\nvariable n equal atoms\ngroup large type 2\n"
                                     "variable l equal count(large)\n"
                                     "print \"CHECK atoms=${n} large=${l}\"\n";
  const auto lmp = run_process({"/usr/bin/lmp", "-in", (dir / "in.check").string(), "-log", "none",
                                "-nocite"});
  EXPECT_EQ(lmp.exit_code, 0) << lmp.out << lmp.err;
  EXPECT_NE(lmp.out.find("CHECK atoms=150 large=75"), std::string::npos) << lmp.out;

  const auto csv = ppipe({"export", "1", "--stage", "place", "--format", "csv", "--store",
                          (dir / ".ppipe").string()});
  EXPECT_EQ(csv.out.rfind("id,component,component_name,diameter,x,y,z\n1,", 0), 0u);
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 151);
  EXPECT_EQ(ppipe({"export", "1", "--stage", "sample", "--store", (dir / ".ppipe").string()}).exit_code, 2);
}

}  // namespace
}  // namespace ppipe::testing
