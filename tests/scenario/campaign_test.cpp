// Whole campaigns through the real binary: caching, kill -9 and resume,
// Ctrl-C, and two runs on one store at once.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

bool process_alive(pid_t pid) { return ::kill(pid, 0) == 0; }

// Workers are started by the orchestrator; their command line names the
// store. After the orchestrator dies, none may be left.
int workers_running(const fs::path& store) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(std::string("worker") + '\0' + store.string()) != std::string::npos) ++count;
  }
  return count;
}

TEST(Campaign, SecondRunExecutesZeroStages) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(2, 300));
  const auto first = ppipe({"run", recipe.string()});
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  EXPECT_EQ(stages_ran(first.out), 8);  // 4 scenes x (sample, place)
  const auto second = ppipe({"run", recipe.string()});
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(stages_ran(second.out), 0);
  EXPECT_NE(second.out.find("8 cached"), std::string::npos) << second.out;
}

TEST(Campaign, KilledRunResumesToTheSameResults) {
  TempDir dir;
  const std::string text = small_recipe(5, 40000);  // 10 scenes, 20 stages
  const auto recipe = write_recipe(dir, text);
  const fs::path store = dir / ".ppipe";

  const pid_t pid = start_process({kPpipe, "run", "-j", "1", recipe.string()}, dir / "out1",
                                  dir / "err1");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (object_count(store) < 3 && std::chrono::steady_clock::now() < deadline &&
         process_alive(pid)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  const auto killed = wait_process(pid, dir / "out1", dir / "err1");
  ASSERT_EQ(killed.signal, SIGKILL) << "the run finished before it could be killed";
  const std::size_t published = object_count(store);
  ASSERT_LT(published, 20u);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(workers_running(store), 0) << "a worker outlived its orchestrator";

  const auto resumed = ppipe({"run", recipe.string()});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(stages_ran(resumed.out), static_cast<int>(20 - published)) << resumed.out;

  TempDir clean;
  const auto fresh = write_recipe(clean, text);
  ASSERT_EQ(ppipe({"run", fresh.string()}).exit_code, 0);
  const std::string expected = all_results(clean / ".ppipe");
  EXPECT_EQ(all_results(store), expected);
  EXPECT_GT(expected.size(), 200u);
}

// A rebuild during a campaign replaces the binary on disk; the workers the
// campaign starts afterwards still run the build it started with. Here the
// campaign runs from a copy that is replaced, after the first result, by
// a file that cannot be executed at all.
TEST(Campaign, ReplacingTheBinaryMidwayDoesNotStopTheCampaign) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(5, 40000));  // 20 stages
  const fs::path store = dir / ".ppipe";
  const fs::path binary = dir / "ppipe";
  fs::copy_file(kPpipe, binary);
  const pid_t pid = start_process({binary.string(), "run", "-j", "1", recipe.string()},
                                  dir / "out", dir / "err");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (object_count(store) < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const std::size_t before_replacement = object_count(store);
  fs::remove(binary);
  std::ofstream(binary) << "not a program\n";  // mode 0644
  const auto finished = wait_process(pid, dir / "out", dir / "err");
  ASSERT_LT(before_replacement, 20u) << "the campaign finished before the binary was replaced";
  EXPECT_EQ(finished.exit_code, 0) << finished.out << finished.err;
  EXPECT_EQ(object_count(store), 20u);
}

// The pid of a worker of this store that is stopped by SIGSTOP now (state
// T in /proc/PID/stat), or -1: one that had already exited (a zombie, or
// gone) cannot be stopped, and the caller tries the next.
pid_t stop_a_running_worker(const fs::path& store) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(std::string("worker") + '\0' + store.string()) == std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (::kill(pid, SIGSTOP) != 0) continue;
    for (int attempt = 0; attempt < 100; ++attempt) {
      std::ifstream stat(entry.path() / "stat");
      std::string line;
      std::getline(stat, line);
      const auto close = line.rfind(')');
      if (close == std::string::npos || close + 2 >= line.size()) break;  // gone
      const char state = line[close + 2];
      if (state == 'T') return pid;
      if (state == 'Z' || state == 'X') break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  return -1;
}

// Ctrl-C while a stage runs, made deterministic: the running worker is
// held stopped (SIGSTOP) before the interrupt, so with one slot the
// campaign cannot finish first; it is let go only once the orchestrator
// has had the interrupt, and then receives the orchestrator's SIGTERM.
TEST(Campaign, InterruptStopsAndResumes) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(5, 40000));  // 20 stages
  const fs::path store = dir / ".ppipe";
  const pid_t pid = start_process({kPpipe, "run", "-j", "1", recipe.string()}, dir / "out",
                                  dir / "err");
  pid_t worker = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (worker < 0 && std::chrono::steady_clock::now() < deadline && process_alive(pid)) {
    if (object_count(store) >= 2) worker = stop_a_running_worker(store);
  }
  ASSERT_GT(worker, 0) << "no running worker could be held";
  const std::size_t published = object_count(store);
  ASSERT_LT(published, 20u);
  ::kill(pid, SIGINT);
  // The orchestrator notices within its 10 ms poll and sends SIGTERM to
  // the worker, which is delivered when the worker continues.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(worker, SIGCONT);
  const auto stopped = wait_process(pid, dir / "out", dir / "err");
  EXPECT_EQ(stopped.exit_code, 130) << stopped.out << stopped.err;
  EXPECT_NE(stopped.out.find("interrupted: run the same command again to resume"),
            std::string::npos) << stopped.out;
  EXPECT_EQ(workers_running(store), 0);
  const auto interrupted =
      ppipe({"query", "--store", store.string(), "--csv",
             "SELECT COUNT(*) AS n FROM stage_runs WHERE status = 'interrupted'"});
  EXPECT_EQ(interrupted.out, "n\n1\n") << interrupted.out << interrupted.err;
  const std::size_t kept = object_count(store);
  const auto resumed = ppipe({"run", recipe.string()});
  EXPECT_EQ(resumed.exit_code, 0);
  EXPECT_EQ(stages_ran(resumed.out), static_cast<int>(20 - kept)) << resumed.out;
  EXPECT_EQ(object_count(store), 20u);
}

TEST(Campaign, TwoRunsAtOnceShareTheWorkWithoutDuplicates) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(4, 20000));  // 16 stages
  const pid_t a = start_process({kPpipe, "run", "-j", "1", recipe.string()}, dir / "a.out", dir / "a.err");
  const pid_t b = start_process({kPpipe, "run", "-j", "1", recipe.string()}, dir / "b.out", dir / "b.err");
  const auto ra = wait_process(a, dir / "a.out", dir / "a.err");
  const auto rb = wait_process(b, dir / "b.out", dir / "b.err");
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_EQ(stages_ran(ra.out) + stages_ran(rb.out), 16) << ra.out << rb.out;
  EXPECT_EQ(object_count(dir / ".ppipe"), 16u);
  const auto check = ppipe({"query", "--store", (dir / ".ppipe").string(), "PRAGMA integrity_check"});
  EXPECT_NE(check.out.find("ok"), std::string::npos) << check.out << check.err;
  const auto runs = ppipe({"query", "--store", (dir / ".ppipe").string(), "--csv",
                           "SELECT COUNT(*) AS runs, SUM(status IN ('done', 'cached')) AS finished "
                           "FROM stage_runs"});
  EXPECT_EQ(runs.out, "runs,finished\n16,16\n");
}

}  // namespace
}  // namespace ppipe::testing
