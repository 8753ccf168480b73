// Where stage jobs run. The orchestrator hands a job (a prepared staging
// folder) to an executor and later collects its outcome; it never knows
// whether the job ran in a child process here, on a cluster node, or (in
// tests) in its own process. Modelled on a build tool's command runner:
// capacity, start, wait, abort.
#pragma once

#include <chrono>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

namespace ppipe::pipeline {

struct Job {
  std::string key;
  std::string stage;
  std::filesystem::path job_dir;  // staging/<key>: job.json in, out/ and failure.json back
  std::string description;        // for the status line
  int cores = 1;                  // its MPI ranks: slots of a local executor's budget
};

// Lost: the job did not get to finish for a reason outside the stage (a
// scheduler's time limit, a failed node, a preemption, a cancel from
// outside): the orchestrator runs it again, up to its retry limit, and a
// LAMMPS stage resumes from its checkpoints.
enum class JobStatus { Succeeded, Failed, PhysicallyInvalid, Cancelled, Lost };

struct JobOutcome {
  std::string key;
  JobStatus status = JobStatus::Failed;
  std::string message;  // one line; empty on success
  double wall_seconds = 0.0;
  std::string host;
  double peak_rss_mb = 0.0;  // of the worker (and its children), when known
  double cpu_seconds = 0.0;
};

class Executor {
 public:
  virtual ~Executor() = default;
  // How many slots there are, and how many the running jobs take.
  virtual std::size_t capacity() const = 0;
  virtual std::size_t running() const = 0;
  // The slots `job` takes: one, unless the executor counts cores (a
  // K-rank stage on this machine takes K). A job larger than the capacity
  // runs alone.
  virtual std::size_t slots_for(const Job& /*job*/) const { return 1; }
  // The most MPI ranks `mpi_ranks: auto` may give a job of `stage` here:
  // a local executor's slots, the Slurm job size the recipe sets for the
  // stage; no limit by default.
  virtual int rank_limit(const std::string& /*stage*/) const {
    return std::numeric_limits<int>::max();
  }
  virtual void start(const Job& job) = 0;
  // Takes over the job an earlier, killed run left computing `job.key`
  // (queued, running, or finished since) instead of starting it again;
  // false when there is none. Called before the job folder is prepared,
  // which must then stay as it is. Its outcome comes from wait_for_one.
  virtual bool adopt(const Job& /*job*/) { return false; }
  // The outcome of one finished job, or nothing if none finished in time.
  virtual std::optional<JobOutcome> wait_for_one(std::chrono::milliseconds timeout) = 0;
  // Stops every running job (this campaign's, and only those); their
  // outcomes are not reported.
  virtual void cancel_all() = 0;
};

}  // namespace ppipe::pipeline
