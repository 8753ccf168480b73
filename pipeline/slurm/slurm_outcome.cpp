#include "pipeline/slurm/slurm_outcome.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "pipeline/job_outcome.h"
#include "pipeline/worker.h"
#include "store/atomic_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::pipeline {

namespace {

std::string where(const SlurmJobRecord& record, const std::string& state,
                  const std::string& reason) {
  const bool says_more = !reason.empty() && reason != "None" && reason != state;
  return fmt::format("Slurm job {} {}{}; log {}", record.label(), state,
                     says_more ? " (" + reason + ")" : "", record.log.string());
}

// 0, 1 or 3 as the worker would have exited, from what it left behind;
// -1 when it left nothing (it never ran, or was killed).
int worker_exit_from_files(const Job& job) {
  if (fs::exists(job.job_dir / "out" / "result.json")) return kWorkerSucceeded;
  try {
    const json failure = json::parse(store::read_file(job.job_dir / "failure.json"));
    return failure.value("physically_invalid", false) ? kWorkerPhysicallyInvalid : kWorkerFailed;
  } catch (const std::exception&) {
    return -1;
  }
}

JobOutcome from_files(const Job& job, int exit_code, const std::string& suffix) {
  JobOutcome outcome = read_job_outcome(job, exit_code, 0);
  if (outcome.status != JobStatus::Succeeded) {
    // worker.log is not where a Slurm task writes: the task's log is.
    if (!fs::exists(job.job_dir / "failure.json")) {
      outcome.message = fmt::format("the worker exited with code {}", exit_code);
    }
    outcome.message += " (" + suffix + ")";
  }
  return outcome;
}

}  // namespace

SlurmStateKind classify_slurm_state(const std::string& state) {
  static const char* const in_flight[] = {
      "PENDING",   "RUNNING",    "SUSPENDED",  "COMPLETING",   "CONFIGURING",  "REQUEUED",
      "REQUEUE_FED", "REQUEUE_HOLD", "RESIZING", "SIGNALING", "STAGE_OUT", "STOPPED",
      "RESV_DEL_HOLD"};
  for (const char* s : in_flight) {
    if (state == s) return SlurmStateKind::InFlight;
  }
  if (state == "COMPLETED") return SlurmStateKind::Completed;
  if (state == "FAILED") return SlurmStateKind::Failed;
  return SlurmStateKind::Lost;
}

JobOutcome outcome_from_slurm_state(const Job& job, const SlurmJobRecord& record,
                                    const std::string& state, const std::string& reason) {
  const std::string suffix = where(record, state, reason);
  switch (classify_slurm_state(state)) {
    case SlurmStateKind::Completed: {
      if (worker_exit_from_files(job) == kWorkerSucceeded) return from_files(job, 0, suffix);
      JobOutcome outcome;
      outcome.key = job.key;
      outcome.status = JobStatus::Failed;
      outcome.message = "the job completed but left no result (" + suffix + ")";
      return outcome;
    }
    case SlurmStateKind::Failed: {
      const int code = worker_exit_from_files(job);
      return from_files(job, code == kWorkerSucceeded || code < 0 ? kWorkerFailed : code,
                        suffix);
    }
    case SlurmStateKind::InFlight:
    case SlurmStateKind::Lost:
      break;
  }
  JobOutcome outcome;
  outcome.key = job.key;
  outcome.status = JobStatus::Lost;
  outcome.message = suffix;
  return outcome;
}

JobOutcome outcome_without_slurm_state(const Job& job, const SlurmJobRecord& record) {
  const int code = worker_exit_from_files(job);
  const std::string suffix = fmt::format("Slurm job {}, no longer listed by squeue; log {}",
                                         record.label(), record.log.string());
  if (code >= 0) return from_files(job, code, suffix);
  JobOutcome outcome;
  outcome.key = job.key;
  outcome.status = JobStatus::Lost;
  outcome.message = "it left no result: " + suffix;
  return outcome;
}

}  // namespace ppipe::pipeline
