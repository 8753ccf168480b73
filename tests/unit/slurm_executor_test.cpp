// The Slurm executor against a fake scheduler: arrays per resource request,
// one listing per poll, outcomes from the job state, back-off, re-attaching
// after a killed run, cancelling exactly the campaign's arrays; and the
// orchestrator driving it over fake stages (lost jobs run again).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "pipeline/local_executor.h"
#include "pipeline/orchestrator.h"
#include "pipeline/slurm/slurm_executor.h"
#include "pipeline/slurm/slurm_job_record.h"
#include "pipeline/slurm/slurm_submission.h"
#include "pipeline/worker.h"
#include "store/atomic_dir.h"
#include "tests/support/fake_stages.h"
#include "tests/support/temp_dir.h"

namespace ppipe::pipeline {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A scheduler in memory. Tasks start PENDING; a test sets their state,
// or lets `run_tasks` run them in this process as a compute node would.
class FakeSlurm final : public SlurmClient {
 public:
  struct Array {
    ArraySubmission submission;
    std::string id;
    std::vector<std::string> states;
  };

  std::string submit(const ArraySubmission& submission) override {
    ++submit_calls;
    if (refuse_submissions > 0) {
      --refuse_submissions;
      throw SlurmError("sbatch: error: Batch job submission failed: Socket timed out");
    }
    // The record naming each task is on disk before sbatch is called.
    for (int t = 0; t < static_cast<int>(submission.tasks); ++t) {
      const fs::path dir = job_dir_of_task(submission.script.parent_path() / "tasks.txt", t);
      records_seen_before_submit += read_slurm_record(dir).has_value();
    }
    Array array{submission, std::to_string(next_id++),
                std::vector<std::string>(submission.tasks, "PENDING")};
    arrays.push_back(array);
    return array.id;
  }

  std::vector<SlurmTaskState> list_jobs(const std::string& job_name) override {
    ++list_calls;
    if (refuse_listings > 0) {
      --refuse_listings;
      throw SlurmError("squeue: error: slurm_load_jobs error: Socket timed out");
    }
    if (on_list) on_list(*this);
    std::vector<SlurmTaskState> tasks;
    for (const auto& a : arrays) {
      if (a.submission.job_name != job_name || forgotten.count(a.id)) continue;
      for (std::size_t t = 0; t < a.states.size(); ++t) {
        tasks.push_back({a.id, static_cast<int>(t), a.states[t], "None", "node1",
                         a.submission.script.string() + " /opt/ppipe worker --task-list x"});
      }
    }
    return tasks;
  }

  void cancel(const std::vector<std::string>& ids) override {
    cancelled.insert(cancelled.end(), ids.begin(), ids.end());
    for (auto& a : arrays) {
      if (std::find(ids.begin(), ids.end(), a.id) == ids.end()) continue;
      for (auto& s : a.states) {
        if (s == "PENDING" || s == "RUNNING") s = "CANCELLED";
      }
    }
  }

  // Runs every PENDING task with the worker, as a node would, unless
  // `fate` names another end for it (by stage and attempt).
  void run_tasks(const stages::StageRegistry& registry) {
    for (auto& a : arrays) {
      for (std::size_t t = 0; t < a.states.size(); ++t) {
        if (a.states[t] != "PENDING") continue;
        const fs::path dir = job_dir_of_task(a.submission.script.parent_path() / "tasks.txt",
                                             static_cast<int>(t));
        const std::string stage =
            nlohmann::json::parse(store::read_file(dir / "job.json")).at("stage");
        const int attempt = ++attempts[dir.string()];
        const auto forced = fate.find({stage, attempt});
        if (forced != fate.end()) {
          a.states[t] = forced->second;
          continue;
        }
        a.states[t] = run_job(dir, registry) == kWorkerSucceeded ? "COMPLETED" : "FAILED";
      }
    }
  }

  std::vector<Array> arrays;
  std::vector<std::string> cancelled;
  std::set<std::string> forgotten;  // arrays past MinJobAge
  std::map<std::pair<std::string, int>, std::string> fate;
  std::map<std::string, int> attempts;  // by job folder
  std::function<void(FakeSlurm&)> on_list;
  int next_id = 100;
  int submit_calls = 0, list_calls = 0, refuse_submissions = 0, refuse_listings = 0;
  int records_seen_before_submit = 0;
};

class SlurmExecutorTest : public ::testing::Test {
 protected:
  SlurmExecutorConfig config(double poll_seconds = 0.01) {
    SlurmExecutorConfig c;
    c.worker_binary = "/opt/ppipe/bin/ppipe-worker-0123";
    c.submissions_dir = dir_ / "staging" / "slurm" / "ppipe-test";
    c.job_name = "ppipe-test";
    c.settings.poll_seconds = poll_seconds;
    c.settings.max_jobs_in_flight = 100;
    c.resources = [this](const Job& job) { return request_by_stage[job.stage]; };
    c.report = [this](const std::string& line) { reported.push_back(line); };
    return c;
  }

  Job job(const std::string& key, const std::string& stage = "compress") {
    const fs::path folder = dir_ / "staging" / key;
    fs::create_directories(folder / "out");
    return {key, stage, folder, stage + " " + key};
  }

  std::vector<JobOutcome> collect(SlurmExecutor& executor, std::size_t count) {
    std::vector<JobOutcome> outcomes;
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (outcomes.size() < count && std::chrono::steady_clock::now() < deadline) {
      if (auto o = executor.wait_for_one(20ms)) outcomes.push_back(*o);
    }
    return outcomes;
  }

  void complete_all(FakeSlurm& slurm, const std::string& state) {
    for (auto& a : slurm.arrays) {
      for (auto& s : a.states) s = state;
    }
  }

  testing::TempDir dir_;
  std::map<std::string, ResourceRequest> request_by_stage = {
      {"compress", {1, 1024, 20}}, {"adhere", {1, 1024, 10}}, {"sample", {1, 1024, 10}}};
  std::vector<std::string> reported;
};

TEST(SlurmClientTest, SbatchGetsOneArgumentPerOptionAndTheWorkerAsScriptArguments) {
  ArraySubmission s;
  s.script = "/store/staging/slurm/x/1/job.sh";
  s.script_arguments = {"/store/bin/ppipe-worker-1", "worker", "--task-list", "/t; rm -rf /"};
  s.job_name = "ppipe-q";
  s.log_pattern = "/store/staging/slurm/x/1/task-%a.log";
  s.tasks = 6;
  s.resources = {2, 2048, 40};
  s.partition = "short";
  s.extra_options = {"--constraint=avx2"};
  const std::vector<std::string> expected = {
      "--parsable", "--job-name=ppipe-q", "--array=0-5",
      "--output=/store/staging/slurm/x/1/task-%a.log", "--ntasks=1", "--cpus-per-task=2",
      "--mem=2048M", "--time=40", "--no-requeue", "--export=ALL", "--partition=short",
      "--constraint=avx2", "/store/staging/slurm/x/1/job.sh", "/store/bin/ppipe-worker-1",
      "worker", "--task-list", "/t; rm -rf /"};
  EXPECT_EQ(sbatch_arguments(s), expected);
}

TEST(SlurmClientTest, SqueueLinesAreReadTaskByTask) {
  const auto tasks = parse_squeue_listing(
      "101|0|COMPLETED|None|node1|/s/a|b/job.sh\n"
      "101|1|NODE_FAIL|NodeDown|node2|/s/a|b/job.sh\n"
      "102|N/A|RUNNING|None|node1|/other\n"
      "garbage\n");
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[1].array_job_id, "101");
  EXPECT_EQ(tasks[1].task, 1);
  EXPECT_EQ(tasks[1].state, "NODE_FAIL");
  EXPECT_EQ(tasks[1].reason, "NodeDown");
  EXPECT_EQ(tasks[0].command, "/s/a|b/job.sh");
}

TEST_F(SlurmExecutorTest, JobsAskingAlikeGoOutAsOneArrayPerRound) {
  FakeSlurm slurm;
  SlurmExecutor executor(slurm, config());
  for (int i = 0; i < 5; ++i) executor.start(job("c" + std::to_string(i), "compress"));
  for (int i = 0; i < 3; ++i) executor.start(job("a" + std::to_string(i), "adhere"));
  executor.start(job("s0", "sample"));  // asks what adhere asks: same array
  EXPECT_EQ(executor.running(), 9u);
  EXPECT_FALSE(executor.wait_for_one(1ms));
  ASSERT_EQ(slurm.submit_calls, 2);
  EXPECT_EQ(slurm.arrays[0].submission.tasks + slurm.arrays[1].submission.tasks, 9u);
  EXPECT_EQ(slurm.records_seen_before_submit, 9);
  // The job script is a file in the submission folder, kept.
  EXPECT_TRUE(fs::exists(slurm.arrays[0].submission.script));
  EXPECT_EQ(slurm.arrays[0].submission.script_arguments[1], "worker");
}

TEST_F(SlurmExecutorTest, OneListingPerPollForEveryJobInFlight) {
  FakeSlurm slurm;
  SlurmExecutor executor(slurm, config(0.05));
  for (int i = 0; i < 20; ++i) executor.start(job("k" + std::to_string(i)));
  executor.wait_for_one(1ms);  // submits (the records are flushed: it takes a while)
  slurm.list_calls = 0;
  const auto until = std::chrono::steady_clock::now() + 300ms;
  while (std::chrono::steady_clock::now() < until) executor.wait_for_one(10ms);
  // 300 ms at a 50 ms interval: about 6 listings, never one per job.
  EXPECT_GE(slurm.list_calls, 3);
  EXPECT_LE(slurm.list_calls, 8);
}

TEST_F(SlurmExecutorTest, OutcomesComeFromTheJobStateAndTheWorkersFiles) {
  FakeSlurm slurm;
  SlurmExecutor executor(slurm, config());
  const Job ok = job("ok"), bad = job("bad"), invalid = job("invalid"), node = job("node");
  for (const Job& j : {ok, bad, invalid, node}) executor.start(j);
  executor.wait_for_one(1ms);
  store::write_file_atomic(ok.job_dir / "out" / "result.json", "{}");
  store::write_file_atomic(bad.job_dir / "failure.json",
                           R"({"physically_invalid": false, "message": "no such input"})");
  store::write_file_atomic(invalid.job_dir / "failure.json",
                           R"({"physically_invalid": true, "message": "overlap 0.3"})");
  auto& states = slurm.arrays[0].states;
  states = {"COMPLETED", "FAILED", "FAILED", "NODE_FAIL"};  // NODE_FAIL's exit code is 0:0
  std::map<std::string, JobOutcome> by_key;
  for (const auto& o : collect(executor, 4)) by_key[o.key] = o;
  ASSERT_EQ(by_key.size(), 4u);
  EXPECT_EQ(by_key["ok"].status, JobStatus::Succeeded);
  EXPECT_EQ(by_key["bad"].status, JobStatus::Failed);
  EXPECT_NE(by_key["bad"].message.find("no such input"), std::string::npos);
  EXPECT_EQ(by_key["invalid"].status, JobStatus::PhysicallyInvalid);
  EXPECT_EQ(by_key["node"].status, JobStatus::Lost);
  const std::string& line = by_key["node"].message;
  EXPECT_NE(line.find("Slurm job 100_3 NODE_FAIL"), std::string::npos) << line;
  EXPECT_NE(line.find("task-3.log"), std::string::npos) << line;
  // Collected: the records are gone.
  for (const Job& j : {ok, bad, invalid, node}) EXPECT_FALSE(read_slurm_record(j.job_dir));
}

TEST_F(SlurmExecutorTest, EveryInfrastructureEndIsLost) {
  for (const char* state : {"TIMEOUT", "NODE_FAIL", "PREEMPTED", "BOOT_FAIL", "CANCELLED",
                            "OUT_OF_MEMORY", "DEADLINE"}) {
    FakeSlurm slurm;
    SlurmExecutor executor(slurm, config());
    executor.start(job(std::string("k") + state));
    executor.wait_for_one(1ms);
    complete_all(slurm, state);
    const auto outcomes = collect(executor, 1);
    ASSERT_EQ(outcomes.size(), 1u) << state;
    EXPECT_EQ(outcomes[0].status, JobStatus::Lost) << state;
    EXPECT_NE(outcomes[0].message.find(state), std::string::npos);
  }
}

TEST_F(SlurmExecutorTest, ARetryAfterATimeoutAsksForTwiceTheTime) {
  FakeSlurm slurm;
  SlurmExecutor executor(slurm, config());
  const Job j = job("slow");
  executor.start(j);
  executor.wait_for_one(1ms);
  complete_all(slurm, "TIMEOUT");
  ASSERT_EQ(collect(executor, 1).size(), 1u);
  executor.start(j);
  executor.wait_for_one(1ms);
  ASSERT_EQ(slurm.arrays.size(), 2u);
  EXPECT_EQ(slurm.arrays[1].submission.resources.time_minutes, 40);
  EXPECT_EQ(slurm.arrays[1].submission.resources.memory_mb, 1024);
}

TEST_F(SlurmExecutorTest, ARefusingControllerIsAskedLessOften) {
  FakeSlurm slurm;
  slurm.refuse_listings = 1000;
  SlurmExecutor executor(slurm, config(0.02));
  executor.start(job("k"));
  const auto until = std::chrono::steady_clock::now() + 400ms;
  while (std::chrono::steady_clock::now() < until) executor.wait_for_one(10ms);
  // Without back-off: about 20 listings; with it 20, 40, 80, 160 ms... .
  EXPECT_LE(slurm.list_calls, 6);
  EXPECT_GE(slurm.list_calls, 2);
  EXPECT_NE(reported.back().find("asking Slurm again in"), std::string::npos);
}

TEST_F(SlurmExecutorTest, ARefusedSubmissionGoesOutAgainThenFailsWithSbatchsWords) {
  FakeSlurm slurm;
  slurm.refuse_submissions = 1;
  SlurmExecutor executor(slurm, config());
  executor.start(job("k"));
  const auto outcomes = [&] {
    const auto until = std::chrono::steady_clock::now() + 500ms;
    while (std::chrono::steady_clock::now() < until && slurm.arrays.empty()) executor.wait_for_one(10ms);
    return slurm.arrays.size();
  }();
  EXPECT_EQ(outcomes, 1u);  // sent once more after the refusal, not twice
  EXPECT_EQ(slurm.submit_calls, 2);

  FakeSlurm refusing;
  refusing.refuse_submissions = 100;
  SlurmExecutor stubborn(refusing, config());
  stubborn.start(job("j"));
  const auto failed = collect(stubborn, 1);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].status, JobStatus::Failed);
  EXPECT_NE(failed[0].message.find("Socket timed out"), std::string::npos);
  EXPECT_EQ(refusing.submit_calls, kMaxSubmissionAttempts);
}

TEST_F(SlurmExecutorTest, ARerunReattachesInsteadOfSubmittingAgain) {
  FakeSlurm slurm;
  const Job running = job("running"), finished = job("finished"), unknown = job("unknown");
  {
    SlurmExecutor first(slurm, config());
    for (const Job& j : {running, finished, unknown}) first.start(j);
    first.wait_for_one(1ms);
    // The orchestrator is killed here: the executor goes without a word.
  }
  ASSERT_EQ(slurm.submit_calls, 1);
  slurm.arrays[0].states = {"RUNNING", "COMPLETED", "PENDING"};
  store::write_file_atomic(finished.job_dir / "out" / "result.json", "{}");

  SlurmExecutor second(slurm, config());
  for (const Job& j : {running, finished, unknown}) EXPECT_TRUE(second.adopt(j));
  EXPECT_FALSE(second.adopt(job("never-submitted")));
  const auto outcomes = collect(second, 1);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(outcomes[0].key, "finished");
  EXPECT_EQ(outcomes[0].status, JobStatus::Succeeded);
  EXPECT_EQ(slurm.submit_calls, 1);  // nothing submitted twice
  EXPECT_EQ(second.running(), 2u);
}

TEST_F(SlurmExecutorTest, ATaskWhoseSbatchAnswerWasLostIsFoundByItsScript) {
  FakeSlurm slurm;
  const Job j = job("k");
  {
    SlurmExecutor first(slurm, config());
    first.start(j);
    first.wait_for_one(1ms);
  }
  // As if the run had died between sbatch and writing the id down.
  const SlurmJobRecord record = *read_slurm_record(j.job_dir);
  fs::remove(record.submission / "array-job-id");
  ASSERT_TRUE(read_slurm_record(j.job_dir)->array_job_id.empty());
  slurm.arrays[0].states = {"RUNNING"};

  SlurmExecutor second(slurm, config());
  ASSERT_TRUE(second.adopt(j));
  EXPECT_FALSE(second.wait_for_one(30ms));
  EXPECT_EQ(read_slurm_record(j.job_dir)->array_job_id, slurm.arrays[0].id);
  EXPECT_EQ(slurm.submit_calls, 1);
}

TEST_F(SlurmExecutorTest, ATaskThatNeverReachedSlurmGoesOutAgain) {
  FakeSlurm slurm;
  const Job j = job("k");
  SlurmJobRecord record{dir_ / "staging" / "slurm" / "gone", dir_ / "staging" / "slurm" / "gone" / "job.sh",
                        0, "", dir_ / "x.log"};
  write_slurm_record(j.job_dir, record);
  SlurmExecutor executor(slurm, config());
  ASSERT_TRUE(executor.adopt(j));
  const auto until = std::chrono::steady_clock::now() + 200ms;
  while (std::chrono::steady_clock::now() < until && slurm.arrays.empty()) executor.wait_for_one(10ms);
  EXPECT_EQ(slurm.submit_calls, 1);
}

TEST_F(SlurmExecutorTest, AJobSlurmForgotIsJudgedByItsFiles) {
  FakeSlurm slurm;
  SlurmExecutor executor(slurm, config());
  const Job done = job("done"), lost = job("lost");
  executor.start(done);
  executor.start(lost);
  executor.wait_for_one(1ms);
  store::write_file_atomic(done.job_dir / "out" / "result.json", "{}");
  slurm.forgotten.insert(slurm.arrays[0].id);
  std::map<std::string, JobStatus> status;
  for (const auto& o : collect(executor, 2)) status[o.key] = o.status;
  EXPECT_EQ(status["done"], JobStatus::Succeeded);
  EXPECT_EQ(status["lost"], JobStatus::Lost);
}

TEST_F(SlurmExecutorTest, CancelAllCancelsExactlyTheArraysInFlight) {
  FakeSlurm slurm;
  slurm.arrays.push_back({{}, "7", {"RUNNING"}});  // another campaign's
  SlurmExecutor executor(slurm, config());
  const Job a = job("a", "compress"), b = job("b", "adhere");
  executor.start(a);
  executor.start(b);
  executor.wait_for_one(1ms);
  executor.cancel_all();
  std::vector<std::string> expected = {slurm.arrays[1].id, slurm.arrays[2].id};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(slurm.cancelled, expected);
  EXPECT_EQ(executor.running(), 0u);
  EXPECT_FALSE(read_slurm_record(a.job_dir));
  EXPECT_EQ(slurm.arrays[0].states[0], "RUNNING");
}

TEST_F(SlurmExecutorTest, TheLocalExecutorRefusesAFolderASlurmJobMayStillWriteInto) {
  FakeSlurm slurm;
  const Job j = job("k");
  {
    SlurmExecutor executor(slurm, config());
    executor.start(j);
    executor.wait_for_one(1ms);
  }
  LocalExecutor local("/bin/false", 1);
  try {
    local.adopt(j);
    FAIL() << "a folder with a Slurm job record was taken for a local run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--executor slurm"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(local.adopt(job("other")));
}

TEST_F(SlurmExecutorTest, ALocalJobWithKRanksTakesKSlots) {
  const fs::path worker = dir_ / "sleeping-worker";
  store::write_file_atomic(worker, "#!/bin/sh\nsleep 2\n");
  fs::permissions(worker, fs::perms::owner_all);
  LocalExecutor local(worker, 4);
  Job four = job("four");
  four.cores = 4;
  EXPECT_EQ(local.slots_for(four), 4u);
  EXPECT_EQ(local.slots_for(job("one")), 1u);
  local.start(four);
  local.start(job("one"));
  EXPECT_EQ(local.running(), 5u);
  local.cancel_all();
  EXPECT_EQ(local.running(), 0u);
  // Slurm counts jobs in flight, whatever their cores (it is asked for them).
  FakeSlurm slurm;
  SlurmExecutor executor(slurm, config());
  EXPECT_EQ(executor.slots_for(four), 1u);
}

// The orchestrator over fake stages, through the Slurm executor.
class SlurmCampaignTest : public SlurmExecutorTest {
 protected:
  RunSummary run(FakeSlurm& slurm, int retries, const std::string& extra = "") {
    auto log = std::make_shared<testing::FakeStageLog>();
    registry_ = testing::make_fake_registry(log);
    const Recipe recipe = parse_recipe(testing::fake_recipe(extra), (dir_ / "r.yaml").string(),
                                       *registry_);
    store::ContentStore store(dir_ / "store");
    ResultsDatabase database(store.database_path(), *registry_);
    slurm.on_list = [this](FakeSlurm& s) { s.run_tasks(*registry_); };
    SlurmExecutorConfig c = config();
    c.submissions_dir = dir_ / "store" / "staging" / "slurm" / "ppipe-test";
    SlurmExecutor executor(slurm, c);
    StatusPrinter printer(stdout, false, /*quiet=*/true);
    Orchestrator orchestrator(recipe, *registry_, store, database, executor, printer);
    RunOptions options;
    options.retries = retries;
    return orchestrator.run(options);
  }
  std::unique_ptr<stages::StageRegistry> registry_;
};

TEST_F(SlurmCampaignTest, ACampaignRunsThroughArraysOneRoundPerWave) {
  FakeSlurm slurm;
  const RunSummary summary = run(slurm, 0);
  EXPECT_EQ(summary.exit_code(), 0);
  EXPECT_EQ(summary.ran, 5u);
  // first; then second and side together; then third; then the group stage.
  EXPECT_LE(slurm.submit_calls, 4);
}

TEST_F(SlurmCampaignTest, ALostJobRunsAgainUpToTheRetryLimit) {
  FakeSlurm slurm;
  slurm.fate[{"second", 1}] = "NODE_FAIL";
  slurm.fate[{"side", 1}] = "TIMEOUT";
  slurm.fate[{"side", 2}] = "PREEMPTED";
  const RunSummary summary = run(slurm, 2);
  EXPECT_EQ(summary.exit_code(), 0);
  EXPECT_EQ(summary.ran, 5u);
  EXPECT_EQ(summary.failed, 0u);

  FakeSlurm unlucky;
  for (int attempt = 1; attempt <= 3; ++attempt) unlucky.fate[{"first", attempt}] = "NODE_FAIL";
  fs::remove_all(dir_ / "store");
  const RunSummary failed = run(unlucky, 1);
  EXPECT_EQ(failed.failed, 1u);
  EXPECT_EQ(unlucky.attempts.size(), 1u);
  EXPECT_EQ(unlucky.attempts.begin()->second, 2);  // the first attempt and one retry
}

}  // namespace
}  // namespace ppipe::pipeline
