// `ppipe query`: JSON in the SELECT's column order, duplicate names
// refused, and the SQL read from a file or from standard input.
#include <gtest/gtest.h>

#include "pipeline/sqlite_connection.h"
#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

class QueryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto recipe = write_recipe(dir_, small_recipe(1, 100));
    ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
    store_ = (dir_ / ".ppipe").string();
  }
  TempDir dir_;
  std::string store_;
};

TEST_F(QueryTest, JsonKeepsTheSelectsColumnOrder) {
  const auto json = ppipe({"query", "--store", store_, "--json",
                           "SELECT 2 AS zeta, 'x' AS alpha, scene_id AS mid FROM scenes "
                           "ORDER BY scene_id LIMIT 1"});
  EXPECT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(json.out, "[\n {\n  \"zeta\": 2,\n  \"alpha\": \"x\",\n  \"mid\": 1\n }\n]\n");
}

TEST_F(QueryTest, JsonRefusesADuplicateColumnName) {
  const auto json = ppipe({"query", "--store", store_, "--json",
                           "SELECT s.scene_id, r.scene_id FROM scenes s JOIN stage_runs r "
                           "USING (scene_id)"});
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_EQ(json.out, "");
  EXPECT_NE(json.err.find("the column name 'scene_id' appears twice"), std::string::npos)
      << json.err;
  EXPECT_NE(json.err.find(" AS "), std::string::npos) << json.err;
  // CSV and the table keep both columns: nothing is lost there.
  const auto csv = ppipe({"query", "--store", store_, "--csv", "SELECT 1 AS a, 2 AS a"});
  EXPECT_EQ(csv.out, "a,a\n1,2\n");
}

TEST_F(QueryTest, SqlFromAFileOrStandardInput) {
  const fs::path file = dir_ / "count.sql";
  std::ofstream(file) << "-- how many scenes\nSELECT COUNT(*) AS n FROM scenes;\n";
  EXPECT_EQ(ppipe({"query", "--store", store_, "--csv", "-f", file.string()}).out, "n\n2\n");
  EXPECT_EQ(ppipe({"query", "--store", store_, "--json", "-f", file.string()}).out,
            "[\n {\n  \"n\": 2\n }\n]\n");
  EXPECT_EQ(ppipe({"query", "--store", store_, "--file", file.string()}).out,
            "n\n-\n2\n(1 row)\n");
  ProcessSetup from_stdin;
  from_stdin.stdin_file = file;
  const auto piped = ppipe({"query", "--store", store_, "--csv", "-f", "-"}, from_stdin);
  EXPECT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.out, "n\n2\n");
  // Standard input empty (/dev/null): no statement.
  const auto empty = ppipe({"query", "--store", store_, "-f", "-"});
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("no SQL statement given"), std::string::npos) << empty.err;
}

TEST_F(QueryTest, SqlGivenTwiceOrNotAtAllOrUnreadableIsBadInput) {
  const fs::path file = dir_ / "count.sql";
  std::ofstream(file) << "SELECT 1";
  EXPECT_EQ(ppipe({"query", "--store", store_, "-f", file.string(), "SELECT 2"}).exit_code, 2);
  const auto none = ppipe({"query", "--store", store_});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no SQL given"), std::string::npos) << none.err;
  const auto missing = ppipe({"query", "--store", store_, "-f", (dir_ / "nope.sql").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.sql: cannot read it"), std::string::npos) << missing.err;
  EXPECT_EQ(ppipe({"query", "--store", store_, "-f", dir_.path().string()}).exit_code, 2);
}

TEST_F(QueryTest, AnOlderDatabaseIsReadAsItIsWithANoteAndRebuiltByTheNextRun) {
  const fs::path database = fs::path(store_) / "results.sqlite";
  {
    // What a database of schema version 1 lacks.
    pipeline::SqliteConnection old(database, false);
    old.execute("DROP VIEW scene_summary; PRAGMA user_version = 1;");
  }
  const auto before = snapshot(store_);
  const auto count = ppipe({"query", "--store", store_, "--csv", "SELECT COUNT(*) AS n FROM scenes"});
  EXPECT_EQ(count.exit_code, 0) << count.err;
  EXPECT_EQ(count.out, "n\n2\n");
  EXPECT_NE(count.err.find("has schema version 1, this ppipe writes 3"), std::string::npos)
      << count.err;
  EXPECT_NE(count.err.find("`ppipe run RECIPE` rebuilds it"), std::string::npos) << count.err;
  const auto missing = ppipe({"query", "--store", store_, "SELECT * FROM scene_summary"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no such table: scene_summary (" + database.string() +
                             " has schema version 1"),
            std::string::npos)
      << missing.err;
  EXPECT_EQ(snapshot(store_), before);  // the query wrote nothing
  // The next run moves it aside and rebuilds it from the store.
  ASSERT_EQ(ppipe({"run", (dir_ / "recipe.yaml").string()}).exit_code, 0);
  EXPECT_TRUE(fs::exists(database.string() + ".schema-v1"));
  const auto rebuilt = ppipe({"query", "--store", store_, "--csv",
                              "SELECT scene_id, components_small_mean_um, sample_status FROM "
                              "scene_summary ORDER BY scene_id"});
  EXPECT_EQ(rebuilt.err, "");
  EXPECT_EQ(rebuilt.out, "scene_id,components_small_mean_um,sample_status\n1,4,cached\n2,5,cached\n");
}

}  // namespace
}  // namespace ppipe::testing
