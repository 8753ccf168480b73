// Bad input through the real binary: one line naming file:line:column,
// exit 2, before anything runs, and nothing written to store or database.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string campaigns_in(const fs::path& store) {
  return ppipe({"query", "--store", store.string(), "--csv",
                "SELECT (SELECT COUNT(*) FROM campaigns), (SELECT COUNT(*) FROM scenes), "
                "(SELECT COUNT(*) FROM stage_runs)"})
      .out;
}

TEST(BadInput, CampaignNameThatIsNotUtf8WritesNothing) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const std::string before = campaigns_in(dir / ".ppipe");
  std::string text = small_recipe(1, 100);
  text.replace(text.find("campaign: scenario"), 18, "campaign: scen\xe9rio");
  write_recipe(dir, text);
  const auto result = ppipe({"run", recipe.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err,
            recipe.string() + ":1:11: the text is not valid UTF-8 (byte 0xe9 at offset 4)\n");
  EXPECT_EQ(campaigns_in(dir / ".ppipe"), before);
}

TEST(BadInput, DuplicateSectionIsRefused) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100) + "placement: {phi0: 0.1}\n");
  const auto result = ppipe({"run", recipe.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, recipe.string() + ":13:1: duplicate key 'placement' (first at " +
                            recipe.string() + ":7:1)\n");
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

TEST(BadInput, HugeValuesAndSweepsEndWithinSeconds) {
  TempDir dir;
  std::string text = small_recipe(1, 100);
  text.replace(text.find("mean_um: 5, std_um: 1"), 21, "mean_um: 1e308, std_um: 1e308");
  const auto huge = write_recipe(dir, text, "huge.yaml");
  std::string grid = small_recipe(1, 100);
  for (const char* path : {"sampling.target_n", "placement.max_attempts", "placement.phi0"}) {
    grid += std::string("    ") + path + ": [";
    for (int i = 1; i <= 10000; ++i) {
      grid += (i > 1 ? ", " : "") + (std::string(path) == "placement.phi0"
                                         ? std::to_string(i * 1e-5)
                                         : std::to_string(i + 100));
    }
    grid += "]\n";
  }
  const auto sweep = write_recipe(dir, grid, "sweep.yaml");
  const auto start = Clock::now();
  const auto by_value = ppipe({"run", huge.string()});
  EXPECT_EQ(by_value.exit_code, 2);
  EXPECT_EQ(by_value.err, huge.string() +
                              ":4:71: components[0].mean_um must be > 0 and <= 1000000 (got 1e+308)\n");
  const auto by_size = ppipe({"run", sweep.string()});
  EXPECT_EQ(by_size.exit_code, 2);
  // [4, 5] x 10000 stays below the limit; the third axis takes it over.
  EXPECT_EQ(by_size.err, sweep.string() + ":14:5: the sweep makes 2000000000000 scenes "
                                          "(2000000000000 grid points x 1 zip rows x 1 replicates); "
                                          "at most 100000\n");
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(20));
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

TEST(BadInput, CompressionRuleIsCheckedBeforeAnyStageRuns) {
  TempDir dir;
  std::string text = small_recipe(1, 100);
  text.replace(text.find("outputs: [sample, place]"), 24,
               "compression: {check_interval: 1000, initial_steps: 1500}\noutputs: [compress]");
  const auto recipe = write_recipe(dir, text);
  const auto result = ppipe({"run", recipe.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, recipe.string() + ":8:52: compression.initial_steps = 1500 must be a "
                                          "multiple of compression.check_interval = 1000\n");
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

TEST(BadInput, FilesThatAreNoRecipe) {
  TempDir dir;
  const auto folder = ppipe({"run", dir.path().string()});
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_EQ(folder.err, dir.path().string() +
                            ": is a directory, not a recipe file (give the YAML file in it)\n");
  const auto device = ppipe({"run", "--store", (dir / "store").string(), "/dev/zero"});
  EXPECT_EQ(device.exit_code, 2);
  EXPECT_EQ(device.err,
            "/dev/zero: is not a regular file (a device, FIFO or socket); a recipe is a YAML file\n");
  const auto two = write_recipe(dir, small_recipe(1, 100) + "---\ncampaign: other\n");
  const auto documents = ppipe({"run", two.string()});
  EXPECT_EQ(documents.exit_code, 2);
  EXPECT_EQ(documents.err.rfind(two.string() + ":13:1: a second YAML document", 0), 0u)
      << documents.err;
  EXPECT_FALSE(fs::exists(dir / "store"));
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

TEST(BadInput, EmptySqlIsBadInput) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  for (const char* sql : {"", "   ", "-- nothing"}) {
    const auto result = ppipe({"query", "--store", (dir / ".ppipe").string(), sql});
    EXPECT_EQ(result.exit_code, 2) << sql;
    EXPECT_EQ(result.err, "ppipe query: no SQL statement given\n") << sql;
  }
}

TEST(BadInput, DamagedDatabaseSaysDeletingItRebuildsIt) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const fs::path database = dir / ".ppipe" / "results.sqlite";
  for (const char* suffix : {"-wal", "-shm"}) fs::remove(database.string() + suffix);
  std::ofstream(database, std::ios::trunc) << std::string(8192, 'x');
  const std::string hint = database.string() +
                           ": SQL error: file is not a database; the database is rebuilt from "
                           "the store: delete it (and its -wal and -shm files) and run the "
                           "command again\n";
  const auto run = ppipe({"run", recipe.string()});
  EXPECT_EQ(run.exit_code, 3);
  // The store was found beside the recipe: a line says which, then the error.
  EXPECT_EQ(run.err, "ppipe: store " + (dir / ".ppipe").string() + "\nppipe run: " + hint);
  const auto query = ppipe({"query", "--store", (dir / ".ppipe").string(), "SELECT 1"});
  EXPECT_EQ(query.exit_code, 3);
  EXPECT_EQ(query.err, "ppipe query: " + hint);
  // The way out works.
  fs::remove(database);
  EXPECT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
}

TEST(BadInput, SlurmThatDoesNotAnswerIsRefusedBeforeAnythingIsWritten) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 50) + "execution: {executor: slurm}\n");
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", (dir / "no-slurm-here").c_str(), 1);
  const auto result = ppipe({"run", recipe.string()});
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--executor slurm: cannot start sbatch"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

}  // namespace
}  // namespace ppipe::testing
