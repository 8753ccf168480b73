// Runs each job as a task of a Slurm job array: `ppipe worker --task-list
// FILE` on a compute node, through a SlurmClient. The orchestrator stays on
// the login node; the store is on a filesystem both see.
//
//   start()        queues the job for the next submission round
//   wait_for_one() submits the queued jobs, one array per resource request,
//                  then asks squeue (once, for every job in flight) at the
//                  poll interval, backing off while the controller is slow
//                  or refuses, and reports each job whose state is final
//   adopt()        takes over a job an earlier, killed run submitted
//   cancel_all()   scancels exactly this campaign's arrays
//
// Each job's Slurm id is in its staging folder (slurm_job_record.h) before
// sbatch is called, and stays there until its outcome is collected; the
// orchestrator reports a job as submitted only after that.
#pragma once

#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pipeline/execution_settings.h"
#include "pipeline/executor.h"
#include "pipeline/slurm/slurm_client.h"
#include "pipeline/slurm/slurm_job_record.h"

namespace ppipe::pipeline {

// Slurm's default MaxArraySize is 1001 (indices 0 to 1000).
inline constexpr std::size_t kMaxArrayTasks = 1000;
// sbatch refusals in a row after which the waiting jobs fail, with its message.
inline constexpr int kMaxSubmissionAttempts = 3;

struct SlurmExecutorConfig {
  std::filesystem::path worker_binary;    // on the shared filesystem
  std::filesystem::path submissions_dir;  // STORE/staging/slurm/<job name>
  std::string job_name;                   // the campaign's, for squeue --name
  SlurmSettings settings;
  std::function<ResourceRequest(const Job&)> resources;
  std::function<void(const std::string&)> report;  // a line for the user
};

class SlurmExecutor final : public Executor {
 public:
  SlurmExecutor(SlurmClient& client, SlurmExecutorConfig config);

  std::size_t capacity() const override { return config_.settings.max_jobs_in_flight; }
  std::size_t running() const override { return waiting_.size() + in_flight_.size(); }
  // The job size the recipe sets for the stage (execution.stages.<stage>.cpus).
  int rank_limit(const std::string& stage) const override {
    const auto override = config_.settings.stages.find(stage);
    if (override != config_.settings.stages.end() && override->second.cpus) {
      return *override->second.cpus;
    }
    return Executor::rank_limit(stage);
  }
  void start(const Job& job) override;
  bool adopt(const Job& job) override;
  std::optional<JobOutcome> wait_for_one(std::chrono::milliseconds timeout) override;
  void cancel_all() override;

 private:
  using Clock = std::chrono::steady_clock;
  struct TrackedJob {
    Job job;
    SlurmJobRecord record;
    Clock::time_point started;
  };
  // What a retried job asks for beyond its estimate, after a TIMEOUT or
  // an OUT_OF_MEMORY: twice the time, twice the memory, each time.
  struct Escalation {
    int time_factor = 1;
    int memory_factor = 1;
  };

  void submit_waiting();
  void submit_array(const ResourceRequest& resources, const std::vector<Job>& jobs);
  void poll();
  void finish(const std::string& key, JobOutcome outcome, const std::string& state);
  void back_off(const std::string& what);
  void say(const std::string& line) const;

  SlurmClient& client_;
  SlurmExecutorConfig config_;
  std::deque<Job> waiting_;
  std::map<std::string, TrackedJob> in_flight_;  // by key
  std::deque<JobOutcome> finished_;
  std::map<std::string, Escalation> escalation_;  // by key
  std::chrono::duration<double> poll_delay_;
  Clock::time_point next_poll_;
  Clock::time_point next_submission_;
  int refused_submissions_ = 0;
};

}  // namespace ppipe::pipeline
