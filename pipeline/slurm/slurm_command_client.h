// The real scheduler: sbatch, squeue and scancel from PATH, each started
// with an argument vector (never a shell), with SLURM_CONF and the rest of
// this process's environment, and given `command_timeout` to answer; a
// command that does not is killed and counts as a refusal.
#pragma once

#include <chrono>

#include "pipeline/slurm/slurm_client.h"

namespace ppipe::pipeline {

class SlurmCommandClient final : public SlurmClient {
 public:
  explicit SlurmCommandClient(std::chrono::seconds command_timeout = std::chrono::seconds(120))
      : timeout_(command_timeout) {}

  // Throws SlurmError unless sbatch runs and squeue reaches a controller:
  // a campaign is refused before anything is written, not after a first
  // round of refusals.
  void check_reachable();

  std::string submit(const ArraySubmission& submission) override;
  std::vector<SlurmTaskState> list_jobs(const std::string& job_name) override;
  void cancel(const std::vector<std::string>& array_job_ids) override;

 private:
  std::chrono::seconds timeout_;
};

}  // namespace ppipe::pipeline
