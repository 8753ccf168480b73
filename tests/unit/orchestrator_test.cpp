// The orchestrator with fake stages and an in-process executor: what runs,
// what is cached, what is skipped, and what lands in the database.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <optional>

#include "pipeline/campaign_manifest.h"
#include "pipeline/dry_run.h"
#include "pipeline/in_process_executor.h"
#include "pipeline/interrupt.h"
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

// A rerun of a campaign whose stage failed: the failed stage is attempted
// again and counted as failed only, never also as cached; cached is what
// the store held, and the parts add up to the stages.
TEST_F(OrchestratorTest, RerunOfAFailureCountsEveryStageOnce) {
  RunOptions options;
  options.keep_going = true;
  const std::string yaml = fake_recipe("outputs: [third]\nsweep:\n  replicates: 2\nbeta: {fail: true}\n");
  const auto first = run(yaml, options);
  const auto again = run(yaml, options);
  for (const auto& s : {first, again}) {
    EXPECT_EQ(s.ran + s.cached + s.failed + s.skipped + s.stopped + s.not_started, s.stages);
  }
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.failed, 2u);   // each replicate's second, attempted again
  EXPECT_EQ(again.skipped, 2u);  // their thirds
  EXPECT_EQ(again.cached, first.ran);
  EXPECT_EQ(static_cast<std::int64_t>(again.cached), count("SELECT COUNT(*) FROM objects"));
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


// An executor in front of the in-process one, to make a run go wrong at a
// chosen point, deterministically.
class ForwardingExecutor : public Executor {
 public:
  explicit ForwardingExecutor(Executor& inner) : inner_(inner) {}
  std::size_t capacity() const override { return inner_.capacity(); }
  std::size_t running() const override { return inner_.running(); }
  void start(const Job& job) override {
    dirs_[job.key] = {job.stage, job.job_dir};
    inner_.start(job);
  }
  std::optional<JobOutcome> wait_for_one(std::chrono::milliseconds timeout) override {
    auto outcome = inner_.wait_for_one(timeout);
    if (outcome && after_) after_(*outcome, dirs_.at(outcome->key).first,
                                  dirs_.at(outcome->key).second);
    return outcome;
  }
  void cancel_all() override { inner_.cancel_all(); }
  // Called with each outcome, its stage and its job folder, before the
  // orchestrator sees it.
  std::function<void(JobOutcome&, const std::string&, const fs::path&)> after_;

 protected:
  Executor& inner_;
  std::map<std::string, std::pair<std::string, fs::path>> dirs_;
};

// Asks for an interrupt the first time the orchestrator waits, with every
// started job still unreported: they are running when the flag is seen.
class InterruptingExecutor final : public ForwardingExecutor {
 public:
  using ForwardingExecutor::ForwardingExecutor;
  std::optional<JobOutcome> wait_for_one(std::chrono::milliseconds) override {
    request_interrupt();
    return std::nullopt;
  }
};

class OrchestratorFailureTest : public OrchestratorTest {
 protected:
  template <typename Wrapper>
  RunSummary run_through(const std::string& yaml, RunOptions options,
                         const std::function<void(Wrapper&)>& setup = {}) {
    auto registry = testing::make_fake_registry(log_);
    const Recipe recipe = parse_recipe(yaml, (dir_ / "r.yaml").string(), *registry);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry);
    InProcessExecutor inner(*registry, 2);
    Wrapper executor(inner);
    if (setup) setup(executor);
    StatusPrinter printer(stdout, false, /*quiet=*/true);
    Orchestrator orchestrator(recipe, *registry, store, database, executor, printer);
    return orchestrator.run(options);
  }

  // A run in which the stage `stage` succeeds but leaves `result_json`
  // (nothing: none) as its result file.
  RunSummary run_with_broken_result(const std::string& yaml, const std::string& stage,
                                    const std::optional<std::string>& result_json) {
    return run_through<ForwardingExecutor>(yaml, {}, [&](ForwardingExecutor& e) {
      e.after_ = [stage, result_json](JobOutcome& outcome, const std::string& of,
                                      const fs::path& job_dir) {
        if (of != stage || outcome.status != JobStatus::Succeeded) return;
        const fs::path result = job_dir / "out" / "result.json";
        ASSERT_TRUE(fs::exists(result));
        if (result_json) {
          std::ofstream(result, std::ios::trunc) << *result_json;
        } else {
          fs::remove(result);
        }
      };
    });
  }

  std::string first_key() {
    return query_text("SELECT key FROM stage_runs WHERE stage = 'first'");
  }
  std::string query_text(const std::string& sql) {
    auto registry = testing::make_fake_registry(log_);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry);
    auto query = database.connection().prepare(sql);
    return query.step() ? query.column_text(0) : "";
  }
};

// A stage that reports success without a result.json has not succeeded:
// nothing is published, its dependents are skipped. Guards the try around
// reading the result and publishing (a mutant that publishes first, or
// records success on a missing file, leaves an object or a 'done' row).
TEST_F(OrchestratorFailureTest, MissingResultFileFailsThePublish) {
  const auto summary = run_with_broken_result(fake_recipe("outputs: [second]\n"), "first",
                                              std::nullopt);
  EXPECT_EQ(summary.ran, 0u);
  EXPECT_EQ(summary.failed, 1u);
  EXPECT_EQ(summary.skipped, 1u);  // second
  EXPECT_EQ(summary.exit_code(), 1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE stage = 'first' AND status = 'failed' "
                  "AND error LIKE 'could not publish the result: %'"),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE stage = 'second' AND status = 'skipped'"),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM objects"), 0);
  store::ContentStore store(dir_ / "store");
  const std::string key = first_key();
  ASSERT_EQ(key.size(), 32u);
  EXPECT_EQ(store.lookup(key), store::LookupResult::Missing);
}

TEST_F(OrchestratorFailureTest, UnparsableResultFileFailsThePublish) {
  const auto summary =
      run_with_broken_result(fake_recipe("outputs: [first]\n"), "first", "{\"value\": ");
  EXPECT_EQ(summary.ran, 0u);
  EXPECT_EQ(summary.failed, 1u);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE stage = 'first' AND status = 'failed' "
                  "AND error LIKE 'could not publish the result: %parse error%'"),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM objects"), 0);
  // The next run, with nothing in the way, computes it afresh.
  const auto again = run(fake_recipe("outputs: [first]\n"));
  EXPECT_EQ(again.ran, 1u);
  EXPECT_EQ(again.cached, 0u);
}

// Every member of a group failed: the group stage is not run over nothing,
// it is skipped with the reason, and counted among the skipped.
TEST_F(OrchestratorFailureTest, GroupWhoseMembersAllFailedIsSkipped) {
  RunOptions keep_going;
  keep_going.keep_going = true;
  const auto summary =
      run(fake_recipe("outputs: [tally]\nalpha: {fail: true}\nsweep:\n  replicates: 2\n"),
          keep_going);
  EXPECT_EQ(summary.failed, 2u);
  EXPECT_EQ(summary.skipped, 1u);
  EXPECT_EQ(summary.ran, 0u);
  EXPECT_EQ(summary.not_started, 0u);
  EXPECT_EQ(summary.exit_code(), 1);
  EXPECT_EQ(std::count(started_.begin(), started_.end(), "tally"), 0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE stage = 'tally' AND status = 'skipped' "
                  "AND error = 'every member scene failed'"),
            1);
}

// A failure without --keep-going stops starting new work. Three replicates
// on an executor of capacity 2: two firsts start (both fail), the third
// first is ready but never started, and the tally still waits for it:
// 2 not started. Guards both terms of not_started (ready and waiting).
TEST_F(OrchestratorFailureTest, NotStartedCountsWhatAStopLeft) {
  const auto summary =
      run(fake_recipe("outputs: [tally]\nalpha: {fail: true}\nsweep:\n  replicates: 3\n"));
  EXPECT_EQ(summary.failed, 2u);
  EXPECT_EQ(summary.not_started, 2u);
  EXPECT_EQ(summary.skipped, 0u);
  EXPECT_EQ(summary.exit_code(), 1);
  EXPECT_EQ(started_, (std::vector<std::string>{"first", "first"}));
  EXPECT_EQ(summary.ran + summary.cached + summary.failed + summary.skipped + summary.stopped +
                summary.not_started,
            summary.stages);
}

// Ctrl-C: the running jobs are cancelled and recorded as interrupted,
// nothing is published, the exit code is 130. The interrupt flag cannot be
// cleared, so the run happens in a child process that reports its summary.
TEST_F(OrchestratorFailureTest, InterruptRecordsTheRunningJobsAsInterrupted) {
  const fs::path report = dir_ / "summary.txt";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int code = 3;
    try {
      const auto s = run_through<InterruptingExecutor>(
          fake_recipe("outputs: [second]\nsweep:\n  replicates: 3\n"), {});
      std::ofstream(report) << s.ran << " " << s.failed << " " << s.skipped << " "
                            << s.not_started << " " << s.interrupted << " " << s.exit_code()
                            << " " << s.stopped << " " << s.stages << " " << s.cached;
      code = 0;
    } catch (...) {
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  std::ifstream in(report);
  std::size_t ran = 9, failed = 9, skipped = 9, not_started = 9, stopped = 9, stages = 0, cached = 9;
  int interrupted = 0, exit_code = 0;
  in >> ran >> failed >> skipped >> not_started >> interrupted >> exit_code >> stopped >> stages >>
      cached;
  EXPECT_EQ(ran, 0u);
  EXPECT_EQ(failed, 0u);
  EXPECT_EQ(skipped, 0u);
  // Two firsts were running and are stopped; the third first was ready and
  // the three seconds waited on their inputs: 4 not started. Every one of
  // the 6 stages is counted once.
  EXPECT_EQ(stopped, 2u);
  EXPECT_EQ(not_started, 4u);
  EXPECT_EQ(stages, 6u);
  EXPECT_EQ(ran + cached + failed + skipped + stopped + not_started, stages);
  EXPECT_EQ(interrupted, 1);
  EXPECT_EQ(exit_code, 130);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE stage = 'first' AND status = "
                  "'interrupted' AND error = 'interrupted'"),
            2);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE status = 'interrupted'"), 2);
  EXPECT_EQ(count("SELECT COUNT(*) FROM objects"), 0);
}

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

// `run --force second`: second and what depends on it run again although
// stored; `beta.verbosity` is not part of the key but the fake stage adds
// it to its value, so the recomputed bytes differ from the stored ones.
TEST_F(OrchestratorTest, ForcedStagesReplaceTheirResultsOnlyWhenTheyDiffer) {
  ASSERT_EQ(run(fake_recipe()).ran, 5u);
  // first = a + b = 2, second = c + first = 3, third = d + second = 4.
  EXPECT_EQ(results(), (std::vector<std::pair<std::string, double>>{
                           {"first", 2}, {"second", 3}, {"side", 3}, {"third", 4}}));
  started_.clear();
  RunOptions force;
  force.targets.force = "second";
  const RunSummary forced = run(fake_recipe("beta: {verbosity: 5}\n"), force);
  EXPECT_EQ(started_, (std::vector<std::string>{"second", "third"}));
  EXPECT_EQ(forced.ran, 2u);
  EXPECT_EQ(forced.forced, 2u);
  EXPECT_EQ(forced.unchanged, 0u);
  EXPECT_EQ(forced.cached, 3u);  // first, side, tally
  // second = 1 + 5 + 2 = 8, third = 1 + 8 = 9; one row each, not two.
  EXPECT_EQ(results(), (std::vector<std::pair<std::string, double>>{
                           {"first", 2}, {"second", 8}, {"side", 3}, {"third", 9}}));
  EXPECT_EQ(count("SELECT COUNT(*) FROM objects WHERE stage = 'second'"), 1);
  // The same again: equal bytes, so nothing changes.
  started_.clear();
  const RunSummary again = run(fake_recipe("beta: {verbosity: 5}\n"), force);
  EXPECT_EQ(again.ran, 2u);
  EXPECT_EQ(again.unchanged, 2u);
  EXPECT_EQ(results(), (std::vector<std::pair<std::string, double>>{
                           {"first", 2}, {"second", 8}, {"side", 3}, {"third", 9}}));
}

// `run --scene`: only that scene's stages; the group stage waits for a
// run that selects all its scenes; the database still knows every scene.
TEST_F(OrchestratorTest, SelectedScenesRunAloneAndTheRestStaysPending) {
  RunOptions one;
  one.targets.scenes = {0};
  const RunSummary first = run(fake_recipe("sweep:\n  replicates: 2\n"), one);
  EXPECT_EQ(first.ran, 4u);  // first, second, third, side of scene 0
  EXPECT_EQ(first.stages, 4u);
  EXPECT_EQ(std::count(started_.begin(), started_.end(), "tally"), 0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM stage_runs WHERE status = 'pending'"), 5);
  const RunSummary rest = run(fake_recipe("sweep:\n  replicates: 2\n"));
  EXPECT_EQ(rest.ran, 5u);  // scene 1's four and the tally
  EXPECT_EQ(rest.cached, 4u);
}

}  // namespace
}  // namespace ppipe::pipeline
