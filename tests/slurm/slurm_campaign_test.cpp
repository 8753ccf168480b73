// `ppipe run --executor slurm` against a real single-node Slurm, started
// for these tests by tools/local-slurm/start.sh (as root) and stopped
// after them: the results equal the local executor's, ready jobs go out as
// arrays, a cancel from outside, a node set down and a time limit are seen
// and retried, a killed orchestrator's rerun submits nothing twice, and
// Ctrl-C leaves nothing of the campaign queued. Without root the tests
// are skipped, saying why.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "tests/scenario/scenario_support.h"
#include "tests/support/skip_policy.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path kSource = PPIPE_SOURCE_DIR;

// Slurm's command-line tools, by full path (the test's processes are
// started without a PATH search).
std::string tool(const std::string& name) {
  for (const char* dir : {"/usr/bin/", "/usr/local/bin/"}) {
    if (fs::exists(std::string(dir) + name)) return dir + name;
  }
  return name;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A blend of two sizes with N particles, compressed by the given protocol.
std::string fault_recipe(const std::string& campaign, int particles, int replicates,
                         const std::string& compression, const std::string& execution) {
  return "campaign: " + campaign + "\n"
         "seed: 7\n"
         "components:\n"
         "  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5, std_um: 1}\n"
         "  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}\n"
         "sampling: {target_n: " + std::to_string(particles) + "}\n"
         "placement: {phi0: 0.05}\n"
         "compression: " + compression + "\n"
         "outputs: [compress]\n"
         "sweep: {replicates: " + std::to_string(replicates) + "}\n"
         "execution:\n"
         "  executor: slurm\n"
         "  poll_seconds: 1\n" + execution;
}

// The cluster, once for all tests of this program; and the time-limit
// campaign, which needs a minute and a half of one core before Slurm
// enforces a one-minute limit, so it runs beside the other tests (there
// are two cores; each test's jobs fit in the other).
class LocalSlurm : public ::testing::Environment {
 public:
  void SetUp() override {
    if (::geteuid() != 0) {
      reason = "needs root to start a local Slurm (slurmd runs as root): run the tests as root";
      return;
    }
    // munged wants every folder above its socket open to all (o+x).
    fs::permissions(dir.path(), fs::perms::owner_all | fs::perms::group_read |
                                    fs::perms::group_exec | fs::perms::others_read |
                                    fs::perms::others_exec);
    ::setenv("SLURM_LOCAL_DIR", (dir / "cluster").c_str(), 1);
    // Ports of its own, so that a cluster started by hand is not disturbed.
    const int base = 17000 + 2 * static_cast<int>(::getpid() % 1000);
    ::setenv("SLURMCTLD_PORT", std::to_string(base).c_str(), 1);
    ::setenv("SLURMD_PORT", std::to_string(base + 1).c_str(), 1);
    const auto start = std::chrono::steady_clock::now();
    const auto started = run_process({(kSource / "tools/local-slurm/start.sh").string()});
    if (started.exit_code != 0) {
      reason = "tools/local-slurm/start.sh failed: " + started.out + started.err;
      failed_to_start = true;
      return;
    }
    std::printf("local Slurm up in %.1f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    up = true;
    ::setenv("SLURM_CONF", (dir / "cluster" / "etc" / "slurm.conf").c_str(), 1);
    // Every sbatch call is counted: a wrapper first in PATH logs it.
    fs::create_directories(dir / "bin");
    std::ofstream(dir / "bin" / "sbatch")
        << "#!/bin/sh\nprintf '%s\\n' \"$*\" >> " << (dir / "sbatch.log").string()
        << "\nexec /usr/bin/sbatch \"$@\"\n";
    fs::permissions(dir / "bin" / "sbatch", fs::perms::owner_all);
    ::setenv("PATH", ((dir / "bin").string() + ":" + std::getenv("PATH")).c_str(), 1);
  }

  void TearDown() override {
    if (time_limit_pid > 0) {
      ::kill(time_limit_pid, SIGKILL);
      wait_process(time_limit_pid, dir / "limit.out", dir / "limit.err");
    }
    if (!up && !failed_to_start) return;
    ::setenv("SLURM_LOCAL_PURGE", "1", 1);
    run_process({(kSource / "tools/local-slurm/stop.sh").string()});
  }

  // Started after the test that sets the node down (which would end this
  // campaign's job too), and waited for by the last test.
  void start_time_limit_campaign() {
    if (time_limit_pid > 0) return;
    // Past the limit, which Slurm enforces 60-90 s after the start, then
    // resumed from the latest of its checkpoints. The fast protocol at
    // N = 2000 took 55 s on one free core of the 2-core test machine, in
    // time for the limit; with a timestep three times shorter (T = 15) it
    // takes about three times as many steps, well past 90 s on such a
    // machine, and the retries (3, each with twice the time) let the
    // resumed run finish. On a machine three times faster the first
    // attempt may end in time, and the test says there was no TIMEOUT:
    // shorten the timestep further there. One rank (auto would give N =
    // 2000 two), so that the other tests' jobs have the other core.
    const std::string text = fault_recipe(
        "slurm-time-limit", 2000, 1,
        "{protocol: fast, timestep_fraction: 15, checkpoint_interval: 10000, mpi_ranks: 1}",
        "  retries: 3\n  stages:\n    compress: {time_minutes: 1}\n");
    time_limit_recipe = write_recipe(limit_dir, text);
    time_limit_pid = start_process({kPpipe, "run", time_limit_recipe.string()},
                                   dir / "limit.out", dir / "limit.err");
  }

  TempDir dir;
  TempDir limit_dir;
  fs::path time_limit_recipe;
  pid_t time_limit_pid = -1;
  bool up = false;
  bool failed_to_start = false;
  std::string reason;
};

LocalSlurm* cluster = static_cast<LocalSlurm*>(::testing::AddGlobalTestEnvironment(new LocalSlurm));

#define REQUIRE_LOCAL_SLURM()                                             \
  do {                                                                    \
    if (cluster->failed_to_start) FAIL() << cluster->reason;              \
    if (!cluster->up) PPIPE_SKIP_OR_FAIL("Slurm tests skipped: " + cluster->reason); \
  } while (0)

struct QueuedTask {
  std::string array_job_id;
  int task = 0;
  std::string state;
};

std::vector<QueuedTask> queued(const std::string& job_name, const std::string& states = "all") {
  const auto listing = run_process({tool("squeue"), "--noheader", "--array", "--states=" + states,
                                    "--name=" + job_name, "--format=%F|%K|%T"});
  std::vector<QueuedTask> tasks;
  std::istringstream lines(listing.out);
  std::string line;
  while (std::getline(lines, line)) {
    const auto a = line.find('|'), b = line.rfind('|');
    if (a == std::string::npos || a == b) continue;
    tasks.push_back({line.substr(0, a), std::atoi(line.substr(a + 1, b - a - 1).c_str()),
                     line.substr(b + 1)});
  }
  return tasks;
}

// The Slurm ids ("123_0") of the campaign's compress jobs in flight now,
// from their records in the staging folders.
std::vector<std::string> compress_jobs_running(const fs::path& store, const std::string& job_name) {
  std::set<std::string> running;
  for (const auto& t : queued(job_name, "RUNNING")) {
    running.insert(t.array_job_id + "_" + std::to_string(t.task));
  }
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(store / "staging", ec)) {
    const fs::path record = entry.path() / "slurm-job.json";
    if (!fs::exists(record)) continue;
    try {
      const auto job = nlohmann::json::parse(read_text(entry.path() / "job.json"));
      const auto r = nlohmann::json::parse(read_text(record));
      const fs::path submission = r.at("submission").get<std::string>();
      const std::string id =
          read_text(submission / "array-job-id") + "_" + std::to_string(r.at("task").get<int>());
      if (job.at("stage") == "compress" && running.count(id)) ids.push_back(id);
    } catch (const std::exception&) {
    }
  }
  return ids;
}

// How often each job folder was submitted: its lines in every task list.
std::map<std::string, int> submitted_folders(const fs::path& store) {
  std::map<std::string, int> submitted;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(store / "staging" / "slurm", ec)) {
    if (entry.path().filename() != "tasks.txt") continue;
    std::istringstream lines(read_text(entry.path()));
    std::string line;
    while (std::getline(lines, line)) ++submitted[line];
  }
  return submitted;
}

template <typename Predicate>
bool wait_until(Predicate ready, std::chrono::seconds limit, pid_t alive = -1) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    if (alive > 0 && ::kill(alive, 0) != 0) return false;
    std::this_thread::sleep_for(200ms);
  }
  return false;
}

// The campaign's sbatch calls, as the wrapper logged their arguments.
std::vector<std::string> sbatch_log(const std::string& job_name) {
  std::ifstream in(cluster->dir / "sbatch.log");
  std::string line;
  std::vector<std::string> calls;
  while (std::getline(in, line)) {
    if (line.find("--job-name=" + job_name + " ") != std::string::npos) calls.push_back(line);
  }
  return calls;
}

int sbatch_calls(const std::string& job_name) {
  return static_cast<int>(sbatch_log(job_name).size());
}

// The tasks of each call: --array=0-N is N + 1 tasks.
std::vector<int> array_sizes(const std::string& job_name) {
  std::vector<int> sizes;
  const std::regex array(R"(--array=0-(\d+))");
  for (const auto& call : sbatch_log(job_name)) {
    std::smatch match;
    if (std::regex_search(call, match, array)) sizes.push_back(std::stoi(match[1]) + 1);
  }
  return sizes;
}

// Results that do not depend on timing (wall seconds, speeds) are equal.
std::string deterministic_results(const fs::path& store) {
  std::istringstream rows(all_results(store));
  std::string row, kept;
  const std::regex timing(R"(seconds|per_second)");
  while (std::getline(rows, row)) {
    if (!std::regex_search(row, timing)) kept += row + "\n";
  }
  return kept;
}

// First: setting the node down ends every job on it, of any campaign.
TEST(SlurmCampaign, ACancelFromOutsideAndADownNodeAreRetried) {
  REQUIRE_LOCAL_SLURM();
  TempDir dir;
  const auto recipe = write_recipe(
      // 1000 particles: the retried compression must still be running when
      // the node goes down (at 300 it finished in 3 s on two idle cores).
      dir, fault_recipe("slurm-faults", 1000, 1,
                        "{protocol: fast, checkpoint_interval: 10000, mpi_ranks: 1}",
                        "  retries: 3\n"));
  const fs::path store = dir / ".ppipe";
  const pid_t pid = start_process({kPpipe, "run", recipe.string()}, dir / "out", dir / "err");

  std::vector<std::string> first;
  ASSERT_TRUE(wait_until([&] { return !(first = compress_jobs_running(store, "ppipe-slurm-faults")).empty(); },
                         60s, pid))
      << read_text(dir / "out") << read_text(dir / "err");
  std::this_thread::sleep_for(2s);
  ASSERT_EQ(run_process({tool("scancel"), first[0]}).exit_code, 0);

  std::vector<std::string> second;
  ASSERT_TRUE(wait_until([&] {
    second = compress_jobs_running(store, "ppipe-slurm-faults");
    return !second.empty() && second[0] != first[0];
  }, 60s, pid)) << read_text(dir / "out");
  std::this_thread::sleep_for(1s);
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  const std::string node = std::string(host).substr(0, std::string(host).find('.'));
  ASSERT_EQ(run_process({tool("scontrol"), "update", "nodename=" + node, "state=down",
                         "reason=ppipe-test"}).exit_code, 0);
  std::this_thread::sleep_for(1s);
  // The node may be back already (ReturnToService=2); then resume is refused.
  run_process({tool("scontrol"), "update", "nodename=" + node, "state=resume"});

  const auto done = wait_process(pid, dir / "out", dir / "err");
  cluster->start_time_limit_campaign();
  ASSERT_EQ(done.exit_code, 0) << done.out << done.err;
  EXPECT_NE(done.out.find("Slurm job " + first[0] + " CANCELLED"), std::string::npos) << done.out;
  EXPECT_NE(done.out.find("Slurm job " + second[0] + " NODE_FAIL"), std::string::npos) << done.out;
  EXPECT_NE(done.out.find("running it again (retry 2 of 3)"), std::string::npos) << done.out;
  const auto phi = ppipe({"query", "--store", store.string(), "--csv",
                          "SELECT value FROM results WHERE stage = 'compress' AND name = 'phi'"});
  EXPECT_NE(phi.out.find("0."), std::string::npos) << phi.out;
}

TEST(SlurmCampaign, GivesTheLocalResultsThroughJobArrays) {
  REQUIRE_LOCAL_SLURM();
  std::string text = read_text(kSource / "recipes" / "quickstart.yaml");
  text = std::regex_replace(text, std::regex("campaign: quickstart"), "campaign: slurm-quickstart");
  text = std::regex_replace(text, std::regex("replicates: 3"), "replicates: 1");
  text += "\nexecution: {poll_seconds: 1}\n";
  TempDir local_dir, slurm_dir;
  const auto local_recipe = write_recipe(local_dir, text);
  const auto slurm_recipe = write_recipe(slurm_dir, text);

  const auto local = ppipe({"run", "--executor", "local", local_recipe.string()});
  ASSERT_EQ(local.exit_code, 0) << local.out << local.err;
  const auto slurm = ppipe({"run", "--executor", "slurm", slurm_recipe.string()});
  ASSERT_EQ(slurm.exit_code, 0) << slurm.out << slurm.err;
  const int stages = stages_ran(slurm.out);
  EXPECT_EQ(stages, stages_ran(local.out));
  const std::string expected = deterministic_results(local_dir / ".ppipe");
  EXPECT_GT(expected.size(), 1000u);
  EXPECT_EQ(deterministic_results(slurm_dir / ".ppipe"), expected);

  // Stages that became ready together went out together: every stage in
  // exactly one array, fewer sbatch calls than stages, and arrays of more
  // than one task (the two scenes' stages, when they finish in one poll).
  const std::vector<int> sizes = array_sizes("ppipe-slurm-quickstart");
  int tasks = 0, largest = 0;
  for (int size : sizes) {
    tasks += size;
    largest = std::max(largest, size);
  }
  EXPECT_EQ(tasks, stages);
  EXPECT_LT(static_cast<int>(sizes.size()), stages);
  EXPECT_GE(largest, 2);
  std::printf("%zu sbatch calls for %d stages, the largest array %d tasks\n", sizes.size(), stages,
              largest);
  EXPECT_NE(slurm.out.find("submitted Slurm array"), std::string::npos) << slurm.out;
  // Each job script is kept in the staging folder.
  EXPECT_TRUE(fs::exists(slurm_dir / ".ppipe" / "staging" / "slurm" / "ppipe-slurm-quickstart"));
}

TEST(SlurmCampaign, AKilledOrchestratorsRerunSubmitsNothingTwice) {
  REQUIRE_LOCAL_SLURM();
  TempDir dir;
  const auto recipe =
      write_recipe(dir, fault_recipe("slurm-kill", 300, 2, "{protocol: fast}", "  retries: 0\n"));
  const fs::path store = dir / ".ppipe";
  const pid_t pid = start_process({kPpipe, "run", recipe.string()}, dir / "out1", dir / "err1");
  // Killed once every stage has gone to Slurm and a compression runs.
  ASSERT_TRUE(wait_until([&] {
    return submitted_folders(store).size() == 6 &&
           !compress_jobs_running(store, "ppipe-slurm-kill").empty();
  }, 60s, pid)) << read_text(dir / "out1") << read_text(dir / "err1");
  ::kill(pid, SIGKILL);
  wait_process(pid, dir / "out1", dir / "err1");
  const int calls_before = sbatch_calls("ppipe-slurm-kill");

  const auto rerun = ppipe({"run", recipe.string()});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.out << rerun.err;
  EXPECT_EQ(sbatch_calls("ppipe-slurm-kill"), calls_before) << rerun.out;
  // Every job folder went to Slurm once, over both runs.
  const auto submitted = submitted_folders(store);
  EXPECT_EQ(submitted.size(), 6u);  // sample, place and compress of two scenes
  for (const auto& [folder, times] : submitted) EXPECT_EQ(times, 1) << folder;
  const auto count = ppipe({"query", "--store", store.string(), "--csv",
                            "SELECT COUNT(*) FROM results WHERE stage = 'compress' AND name = 'phi'"});
  EXPECT_NE(count.out.find("2"), std::string::npos) << count.out;
}

TEST(SlurmCampaign, InterruptLeavesNoJobOfTheCampaignQueued) {
  REQUIRE_LOCAL_SLURM();
  TempDir dir;
  const auto recipe =
      write_recipe(dir, fault_recipe("slurm-interrupt", 300, 2, "{protocol: fast}", ""));
  const fs::path store = dir / ".ppipe";
  const pid_t pid = start_process({kPpipe, "run", recipe.string()}, dir / "out", dir / "err");
  ASSERT_TRUE(wait_until([&] { return !compress_jobs_running(store, "ppipe-slurm-interrupt").empty(); },
                         60s, pid))
      << read_text(dir / "out") << read_text(dir / "err");
  ::kill(pid, SIGINT);
  const auto stopped = wait_process(pid, dir / "out", dir / "err");
  EXPECT_EQ(stopped.exit_code, 130) << stopped.out << stopped.err;
  EXPECT_TRUE(queued("ppipe-slurm-interrupt", "PENDING,RUNNING,SUSPENDED,COMPLETING").empty());
  // No record is left that a rerun would re-attach to.
  for (const auto& entry : fs::directory_iterator(store / "staging")) {
    EXPECT_FALSE(fs::exists(entry.path() / "slurm-job.json")) << entry.path();
  }
  EXPECT_TRUE(std::regex_search(stopped.out, std::regex("cancelled [12] Slurm arrays? of this campaign")))
      << stopped.out;
}

// A compression with two ranks asks Slurm for two tasks, and its driver
// is started inside the job by srun (mpi_launcher auto; the local
// cluster's MpiDefault is pmix) as one two-rank MPI job.
TEST(SlurmCampaign, ATwoRankStageAsksForTwoTasksAndRunsUnderSrun) {
  REQUIRE_LOCAL_SLURM();
  TempDir dir;
  const auto recipe = write_recipe(
      dir, fault_recipe("slurm-ranks", 300, 1, "{protocol: fast, mpi_ranks: 2}", ""));
  const fs::path store = dir / ".ppipe";
  const auto done = ppipe({"run", recipe.string()});
  ASSERT_EQ(done.exit_code, 0) << done.out << done.err;
  int two_tasks = 0, one_task = 0;
  for (const auto& call : sbatch_log("ppipe-slurm-ranks")) {
    if (call.find("--ntasks=2 --cpus-per-task=1 ") != std::string::npos) ++two_tasks;
    if (call.find("--ntasks=1 ") != std::string::npos) ++one_task;
  }
  EXPECT_EQ(two_tasks, 1);  // compress
  EXPECT_EQ(one_task, 2);   // sample, place
  EXPECT_NE(done.out.find("2 tasks, "), std::string::npos) << done.out;
  const auto ranks = ppipe({"query", "--store", store.string(), "--csv",
                            "SELECT value FROM results WHERE stage = 'compress' AND name = "
                            "'mpi_ranks'"});
  EXPECT_NE(ranks.out.find("2"), std::string::npos) << ranks.out;
  std::string log;
  for (const auto& entry : fs::recursive_directory_iterator(store / "objects")) {
    if (entry.path().filename() == "lammps.log") log += read_text(entry.path());
  }
  EXPECT_NE(log.find(": srun --ntasks=2 --cpus-per-task=1 --kill-on-bad-exit=1 "),
            std::string::npos)
      << log.substr(0, 2000);
}

// Last: by now the campaign started after the node-down test has been
// stopped by its time limit at least once, and finished from its checkpoint.
TEST(SlurmCampaign, AJobPastItsTimeLimitResumesFromItsCheckpoint) {
  REQUIRE_LOCAL_SLURM();
  cluster->start_time_limit_campaign();  // when the tests before it were filtered out
  const auto done = wait_process(cluster->time_limit_pid, cluster->dir / "limit.out",
                                 cluster->dir / "limit.err");
  cluster->time_limit_pid = -1;
  ASSERT_EQ(done.exit_code, 0) << done.out << done.err;
  EXPECT_NE(done.out.find(" TIMEOUT"), std::string::npos) << done.out;
  const auto resumed = ppipe({"query", "--store", (cluster->limit_dir / ".ppipe").string(), "--csv",
                              "SELECT value FROM results WHERE stage = 'compress' AND name = 'resumed'"});
  EXPECT_NE(resumed.out.find("1"), std::string::npos) << resumed.out << done.out;
}

}  // namespace
}  // namespace ppipe::testing
