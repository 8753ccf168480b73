// Everything ppipe asks of Slurm, behind one small interface: submit a job
// array, list this campaign's jobs, cancel some. SlurmCommandClient runs
// sbatch, squeue and scancel; tests put a fake scheduler here and assert
// on what was submitted. Nothing else in ppipe talks to Slurm.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace ppipe::pipeline {

// What one job (one array task) asks for. Ordered, so that jobs asking
// alike are grouped into one array.
// tasks: the MPI ranks of a LAMMPS stage (--ntasks, one cpu each, so
// that srun or mpirun can start one rank per task); cpus: the cores of
// its one task for any other stage (--cpus-per-task).
struct ResourceRequest {
  int cpus = 1;
  int memory_mb = 1024;
  int time_minutes = 10;
  int tasks = 1;
  auto tied() const { return std::tie(cpus, memory_mb, time_minutes, tasks); }
  bool operator<(const ResourceRequest& o) const { return tied() < o.tied(); }
  bool operator==(const ResourceRequest& o) const { return tied() == o.tied(); }
};

struct ArraySubmission {
  std::filesystem::path script;               // the job script ppipe wrote
  std::vector<std::string> script_arguments;  // passed to it as "$@"
  std::string job_name;                       // the campaign's, for squeue --name
  std::filesystem::path log_pattern;          // --output, with %a for the task
  std::size_t tasks = 0;                      // --array=0-(tasks-1)
  ResourceRequest resources;
  std::string partition, account, qos;        // empty: not passed
  std::vector<std::string> extra_options;     // from the recipe, one argument each
};

// One array task as squeue lists it.
struct SlurmTaskState {
  std::string array_job_id;  // the id sbatch printed
  int task = -1;             // the array index
  std::string state;         // COMPLETED, TIMEOUT, NODE_FAIL, ...
  std::string reason;
  std::string nodes;
  std::string command;       // the job script's path: which submission it is
};

// Slurm did not do what was asked (refused, timed out, not installed).
class SlurmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SlurmClient {
 public:
  virtual ~SlurmClient() = default;
  // Submits the array and returns its job id. Throws SlurmError.
  virtual std::string submit(const ArraySubmission& submission) = 0;
  // Every task of this user's jobs named `job_name`, finished ones included
  // while the controller remembers them: one call for all jobs in flight.
  // Throws SlurmError.
  virtual std::vector<SlurmTaskState> list_jobs(const std::string& job_name) = 0;
  // Cancels whole arrays, in one call. Throws SlurmError.
  virtual void cancel(const std::vector<std::string>& array_job_ids) = 0;
};

// The sbatch argument vector for `submission` (without "sbatch" itself).
std::vector<std::string> sbatch_arguments(const ArraySubmission& submission);

// The squeue format ppipe reads, and the reading of its lines; lines it
// cannot read are left out.
extern const char* const kSqueueFormat;
std::vector<SlurmTaskState> parse_squeue_listing(const std::string& text);

}  // namespace ppipe::pipeline
