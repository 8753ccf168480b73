// The orchestrator with fake stages and an in-process executor: what runs,
// what is cached, what is skipped, and what lands in the database.
#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/campaign_manifest.h"
#include "pipeline/dry_run.h"
#include "pipeline/in_process_executor.h"
#include "pipeline/orchestrator.h"
#include "tests/support/fake_stages.h"
#include "tests/support/temp_dir.h"

namespace ppipe::pipeline {
namespace {

namespace fs = std::filesystem;
using testing::fake_recipe;
using testing::FakeStageLog;

class OrchestratorTest : public ::testing::Test {
 protected:
  // Runs `yaml` on the test's store; returns the summary. Jobs started are
  // appended to started_.
  RunSummary run(const std::string& yaml, RunOptions options = {}, int version_of_second = 1) {
    auto registry = testing::make_fake_registry(log_, version_of_second);
    const Recipe recipe = parse_recipe(yaml, (dir_ / "r.yaml").string(), *registry);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry);
    InProcessExecutor executor(*registry, 2);
    StatusPrinter printer(stdout, false, /*quiet=*/true);
    Orchestrator orchestrator(recipe, *registry, store, database, executor, printer);
    RunSummary summary = orchestrator.run(options);
    for (const auto& job : executor.started()) started_.push_back(job.stage);
    return summary;
  }

  std::vector<std::pair<std::string, double>> results() {
    auto registry = testing::make_fake_registry(log_);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry);
    auto query = database.connection().prepare(
        "SELECT stage, value FROM results WHERE name = 'value' ORDER BY scene_id, stage");
    std::vector<std::pair<std::string, double>> rows;
    while (query.step()) rows.emplace_back(query.column_text(0), query.column_double(1));
    return rows;
  }

  std::int64_t count(const std::string& sql) {
    auto registry = testing::make_fake_registry(log_);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry);
    return database.connection().scalar_int(sql);
  }

  testing::TempDir dir_;
  std::shared_ptr<FakeStageLog> log_ = std::make_shared<FakeStageLog>();
  std::vector<std::string> started_;
};

TEST_F(OrchestratorTest, SecondRunExecutesNothing) {
  const auto first = run(fake_recipe());
  EXPECT_EQ(first.ran, 5u);  // first, second, third, side and the group stage tally
  EXPECT_EQ(first.exit_code(), 0);
  started_.clear();
  const auto second = run(fake_recipe());
  EXPECT_EQ(second.ran, 0u);
  EXPECT_EQ(second.cached, 5u);
  EXPECT_TRUE(started_.empty());
}

TEST_F(OrchestratorTest, DataFlowsAlongTheGraph) {
  run(fake_recipe("alpha: {a: 1, b: 2}\nbeta: {c: 10}\ngamma: {d: 100}\ndelta: {e: 1000}\n"));
  // first = a + b; second = first + c; third = second + d; side = first + e
  const std::vector<std::pair<std::string, double>> expected = {
      {"first", 3}, {"second", 13}, {"side", 1003}, {"third", 113}};
  EXPECT_EQ(results(), expected);
}

TEST_F(OrchestratorTest, OnlyWhatTheRequestedOutputsNeedRuns) {
  run(fake_recipe("outputs: [second]\n"));
  EXPECT_EQ(started_, (std::vector<std::string>{"first", "second"}));
}

TEST_F(OrchestratorTest, SharedInstancesRunOnce) {
  const auto summary =
      run(fake_recipe("outputs: [third]\nsweep:\n  grid:\n    gamma.d: [1, 2, 3]\n"));
  EXPECT_EQ(summary.ran, 5u);  // first and second once, third three times
  EXPECT_EQ(std::count(started_.begin(), started_.end(), "first"), 1);
  EXPECT_EQ(std::count(started_.begin(), started_.end(), "second"), 1);
  EXPECT_EQ(std::count(started_.begin(), started_.end(), "third"), 3);
  EXPECT_EQ(count("SELECT COUNT(*) FROM results WHERE stage = 'first'"), 3);  // one per scene
}

TEST_F(OrchestratorTest, ChangingOneParameterRerunsOnlyWhatReadsIt) {
  run(fake_recipe());
  started_.clear();
  run(fake_recipe("gamma: {d: 5}\n"));
  EXPECT_EQ(started_, std::vector<std::string>{"third"});
}

TEST_F(OrchestratorTest, VersionBumpRerunsTheStageAndItsDescendants) {
  run(fake_recipe());
  started_.clear();
  run(fake_recipe(), {}, /*version_of_second=*/2);
  EXPECT_EQ(started_, (std::vector<std::string>{"second", "third"}));
}

TEST_F(OrchestratorTest, AddingReplicatesKeepsExistingResults) {
  run(fake_recipe("sweep:\n  replicates: 2\n"));
  started_.clear();
  const auto summary = run(fake_recipe("sweep:\n  replicates: 3\n"));
  EXPECT_EQ(summary.cached, 8u);
  EXPECT_EQ(summary.ran, 5u);  // the third replicate, and the group stage over all three
}

TEST_F(OrchestratorTest, FailureSkipsDependentsAndStops) {
  const auto summary = run(fake_recipe("beta: {fail: true}\n"));
  EXPECT_EQ(summary.failed, 1u);
  EXPECT_EQ(summary.skipped, 1u);  // third
  EXPECT_EQ(summary.exit_code(), 1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE stage = 'second' AND status = 'failed' "
                  "AND error = 'told to fail'"),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE stage = 'third' AND status = 'skipped'"),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM objects WHERE stage = 'second'"), 0);
}

TEST_F(OrchestratorTest, KeepGoingRunsWhatDoesNotDependOnTheFailure) {
  RunOptions options;
  options.keep_going = true;
  const auto summary = run(
      fake_recipe("outputs: [third]\nsweep:\n  grid:\n    beta.fail: [true, false]\n"), options);
  EXPECT_EQ(summary.failed, 1u);
  EXPECT_EQ(summary.skipped, 1u);
  EXPECT_EQ(summary.ran, 3u);  // first, the good second, its third
  EXPECT_EQ(count("SELECT COUNT(*) FROM results WHERE stage = 'third'"), 1);
}

TEST_F(OrchestratorTest, PhysicallyInvalidIsRecordedAsSuch) {
  const auto summary = run(fake_recipe("outputs: [second]\nbeta: {invalid: true}\n"));
  EXPECT_EQ(summary.failed, 1u);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE status = 'invalid' AND "
                  "error LIKE 'physically invalid: told to be invalid'"),
            1);
}

TEST_F(OrchestratorTest, CorruptObjectIsRecomputedNotUsed) {
  run(fake_recipe("outputs: [first]\n"));
  store::ContentStore store(dir_ / "store");
  const auto keys = store.list_objects();
  ASSERT_EQ(keys.size(), 1u);
  std::ofstream(store.object_dir(keys[0]) / "value.txt") << "666";  // damage it
  started_.clear();
  run(fake_recipe("outputs: [first]\n"));
  EXPECT_EQ(started_, std::vector<std::string>{"first"});
  EXPECT_EQ(store.lookup(keys[0]), store::LookupResult::Valid);
}

// A dry run lists what would run and what is cached, and creates nothing:
// not even the store folder.
TEST_F(OrchestratorTest, DryRunRunsNothingAndListsWhatWould) {
  auto registry = testing::make_fake_registry(log_);
  const Recipe recipe = parse_recipe(fake_recipe(), (dir_ / "r.yaml").string(), *registry);
  const DryRunReport fresh = dry_run(recipe, *registry, dir_ / "store");
  EXPECT_EQ(fresh.to_run.size(), 5u);
  EXPECT_EQ(fresh.cached, 0u);
  EXPECT_FALSE(fs::exists(dir_ / "store"));

  run(fake_recipe("outputs: [first]\n"));
  started_.clear();
  const DryRunReport partly = dry_run(recipe, *registry, dir_ / "store");
  EXPECT_EQ(partly.cached, 1u);  // first
  EXPECT_EQ(partly.to_run.size(), 4u);
  EXPECT_EQ(partly.to_run.front().rfind("second (", 0), 0u) << partly.to_run.front();
  EXPECT_TRUE(started_.empty());
}

TEST_F(OrchestratorTest, DatabaseIsRebuiltFromTheStore) {
  run(fake_recipe("sweep:\n  replicates: 2\n"));
  const auto before = results();
  fs::remove(dir_ / "store" / "results.sqlite");
  fs::remove(dir_ / "store" / "results.sqlite-wal");
  fs::remove(dir_ / "store" / "results.sqlite-shm");
  {
    auto registry = testing::make_fake_registry(log_);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry);
    ASSERT_TRUE(database.created());
    EXPECT_EQ(rebuild_database(store, database), 1u);
  }
  EXPECT_EQ(results(), before);
  started_.clear();
  EXPECT_EQ(run(fake_recipe("sweep:\n  replicates: 2\n")).ran, 0u);
}

TEST_F(OrchestratorTest, SeedsDifferByReplicateAndStage) {
  run(fake_recipe("outputs: [first]\nsweep:\n  replicates: 2\n"));
  ASSERT_EQ(log_->runs.size(), 2u);
  EXPECT_NE(log_->runs[0], log_->runs[1]);
}

}  // namespace
}  // namespace ppipe::pipeline

namespace ppipe::pipeline {
namespace {


class GroupStageTest : public OrchestratorTest {
 protected:
  double result(const std::string& name) {
    auto registry = testing::make_fake_registry(log_);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry);
    auto query = database.connection().prepare(
        "SELECT value FROM results WHERE stage = 'tally' AND name = ?1");
    query.bind(1, name);
    return query.step() ? query.column_double(0) : -1;
  }
};

TEST_F(GroupStageTest, OneNodePerGroupOverItsMembers) {
  // alpha.a in {1, 2} x 3 replicates: one group (alpha.a is "across").
  // first = a + b (b = 1): 2+2+2 + 3+3+3 = 15.
  const auto summary =
      run(fake_recipe("outputs: [tally]\nsweep:\n  replicates: 3\n  grid:\n    alpha.a: [1, 2]\n"));
  EXPECT_EQ(summary.ran, 7u);  // six first, one tally
  EXPECT_EQ(result("sum"), 15);
  EXPECT_EQ(result("members"), 6);
  EXPECT_EQ(count("SELECT COUNT(*) FROM results WHERE stage = 'tally' AND name = 'sum'"), 1);
}

TEST_F(GroupStageTest, SplitsByValuesNotAcross) {
  // beta.c is not "across", but tally does not need second: scenes that
  // differ only in beta.c share their first, and form separate groups.
  run(fake_recipe("outputs: [tally]\nsweep:\n  grid:\n    beta.c: [1, 2]\n"));
  EXPECT_EQ(count("SELECT COUNT(*) FROM results WHERE stage = 'tally' AND name = 'sum'"), 2);
}

TEST_F(GroupStageTest, FailedMembersAreExcludedAndCounted) {
  RunOptions keep_going;
  keep_going.keep_going = true;
  const std::string yaml =
      fake_recipe("outputs: [tally]\nsweep:\n  replicates: 2\n  grid:\n    alpha.fail: [false, true]\n");
  const auto summary = run(yaml, keep_going);
  EXPECT_EQ(summary.failed, 2u);
  EXPECT_EQ(result("excluded"), 2);
  EXPECT_EQ(result("sum"), 4);  // the two good replicates: (1 + 1) each
  EXPECT_EQ(summary.exit_code(), 1);

  // Same failures again: the failed members are retried, the tally over
  // the same survivors is a cache hit.
  started_.clear();
  const auto again = run(yaml, keep_going);
  EXPECT_EQ(std::count(started_.begin(), started_.end(), "tally"), 0);
  EXPECT_EQ(again.failed, 2u);
}

TEST_F(GroupStageTest, GroupParametersChangeOnlyTheGroupStage) {
  run(fake_recipe("outputs: [tally]\nsweep:\n  replicates: 2\n"));
  started_.clear();
  run(fake_recipe("outputs: [tally]\nepsilon: {scale: 10}\nsweep:\n  replicates: 2\n"));
  EXPECT_EQ(started_, std::vector<std::string>{"tally"});
  EXPECT_EQ(result("sum"), 40);
}

TEST_F(GroupStageTest, AddingAReplicateRecomputesTheGroup) {
  run(fake_recipe("outputs: [tally]\nsweep:\n  replicates: 2\n"));
  started_.clear();
  run(fake_recipe("outputs: [tally]\nsweep:\n  replicates: 3\n"));
  EXPECT_EQ(started_, (std::vector<std::string>{"first", "tally"}));
  EXPECT_EQ(result("members"), 3);
}

}  // namespace
}  // namespace ppipe::pipeline
