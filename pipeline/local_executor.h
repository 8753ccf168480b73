// Runs each job as a child process on this machine, N slots at once (a
// job with K MPI ranks takes K of them):
//   <launcher...> <worker binary> worker <job dir> --parent-pid <pid>
// started with an argument vector (posix_spawn, never a shell), in its own
// process group, with stdout and stderr in <job dir>/worker.log. The
// worker asks the kernel to kill it if this process dies, so a killed
// campaign leaves no orphans computing into the store.
#pragma once

#include <sys/types.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pipeline/executor.h"

namespace ppipe::pipeline {

class LocalExecutor final : public Executor {
 public:
  LocalExecutor(std::filesystem::path worker_binary, std::size_t slots);
  ~LocalExecutor() override;

  std::size_t capacity() const override { return slots_; }
  // Slots in use: a job with K MPI ranks runs K processes, and takes K.
  std::size_t running() const override;
  std::size_t slots_for(const Job& job) const override {
    return job.cores > 1 ? static_cast<std::size_t>(job.cores) : 1;
  }
  // A K-rank job on fewer than K slots would share cores with itself.
  int rank_limit(const std::string& /*stage*/) const override {
    return static_cast<int>(std::max<std::size_t>(1, slots_));
  }
  void start(const Job& job) override;
  // Never takes a job over; refuses (throws) a folder that a Slurm job of
  // an earlier run may still be computing into.
  bool adopt(const Job& job) override;
  std::optional<JobOutcome> wait_for_one(std::chrono::milliseconds timeout) override;
  void cancel_all() override;

 private:
  struct RunningJob {
    Job job;
    std::chrono::steady_clock::time_point started;
  };

  std::filesystem::path worker_binary_;
  std::size_t slots_;
  std::map<pid_t, RunningJob> running_;
};

}  // namespace ppipe::pipeline
