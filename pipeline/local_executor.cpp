#include "pipeline/local_executor.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "pipeline/job_outcome.h"
#include "pipeline/results_database.h"
#include "pipeline/slurm/slurm_job_record.h"

extern char** environ;

namespace ppipe::pipeline {

LocalExecutor::LocalExecutor(std::filesystem::path worker_binary, std::size_t slots)
    : worker_binary_(std::move(worker_binary)), slots_(slots == 0 ? 1 : slots) {}

LocalExecutor::~LocalExecutor() { cancel_all(); }

std::size_t LocalExecutor::running() const {
  std::size_t slots = 0;
  for (const auto& [pid, job] : running_) slots += slots_for(job.job);
  return slots;
}

bool LocalExecutor::adopt(const Job& job) {
  if (std::filesystem::exists(job.job_dir / kSlurmRecordFile)) {
    throw std::runtime_error(
        "a Slurm job of an earlier run may still compute into " + job.job_dir.string() +
        ": run with --executor slurm to take it over (or scancel it and remove " +
        kSlurmRecordFile + ")");
  }
  return false;
}

void LocalExecutor::start(const Job& job) {
  const std::string job_dir = job.job_dir.string();
  const std::string log = (job.job_dir / "worker.log").string();
  const std::string parent = std::to_string(::getpid());
  std::vector<std::string> arguments = {worker_binary_.string(), "worker", job_dir,
                                        "--parent-pid", parent};
  std::vector<char*> argv;
  for (auto& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Its own process group: Ctrl-C reaches the orchestrator only, which then
  // stops the children itself, in order.
  posix_spawnattr_setpgroup(&attributes, 0);
  short flags = POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK;
  sigset_t no_signals;
  sigemptyset(&no_signals);
  posix_spawnattr_setsigmask(&attributes, &no_signals);
  posix_spawnattr_setflags(&attributes, flags);

  pid_t pid = 0;
  const int rc = posix_spawn(&pid, worker_binary_.c_str(), &actions, &attributes, argv.data(),
                             environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + worker_binary_.string() + ": " +
                             std::strerror(rc));
  }
  running_[pid] = {job, std::chrono::steady_clock::now()};
}

std::optional<JobOutcome> LocalExecutor::wait_for_one(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (auto it = running_.begin(); it != running_.end(); ++it) {
      int status = 0;
      const pid_t done = ::waitpid(it->first, &status, WNOHANG);
      if (done != it->first) continue;
      const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      const int signal_number = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      JobOutcome outcome = read_job_outcome(it->second.job, exit_code, signal_number);
      outcome.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                           it->second.started).count();
      outcome.host = host_name();
      running_.erase(it);
      return outcome;
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void LocalExecutor::cancel_all() {
  for (const auto& [pid, job] : running_) ::kill(-pid, SIGTERM);
  // Give the workers a moment to stop cleanly, then make sure.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!running_.empty() && std::chrono::steady_clock::now() < deadline) {
    for (auto it = running_.begin(); it != running_.end();) {
      int status = 0;
      if (::waitpid(it->first, &status, WNOHANG) == it->first) {
        it = running_.erase(it);
      } else {
        ++it;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const auto& [pid, job] : running_) {
    ::kill(-pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
  }
  running_.clear();
}

}  // namespace ppipe::pipeline
