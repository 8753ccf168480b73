// Turning how Slurm says a job ended into a JobOutcome. The job's state
// decides, never its exit code alone (a NODE_FAIL can report 0:0); the
// worker's files say the rest (result.json, failure.json with
// physically_invalid, usage.json).
#pragma once

#include <string>

#include "pipeline/executor.h"
#include "pipeline/slurm/slurm_job_record.h"

namespace ppipe::pipeline {

enum class SlurmStateKind {
  InFlight,   // PENDING, RUNNING, COMPLETING, ...: ask again later
  Completed,  // the worker finished: its files say how
  Failed,     // the worker (or its script) exited non-zero
  Lost,       // TIMEOUT, NODE_FAIL, PREEMPTED, BOOT_FAIL, CANCELLED, OUT_OF_MEMORY, ...
};

SlurmStateKind classify_slurm_state(const std::string& state);

// The outcome of a job Slurm reports in `state`, a final one. The message
// of anything but success names the Slurm job, its state and its log.
JobOutcome outcome_from_slurm_state(const Job& job, const SlurmJobRecord& record,
                                    const std::string& state, const std::string& reason);

// The outcome of a job Slurm no longer lists: from the worker's files when
// it finished, Lost otherwise.
JobOutcome outcome_without_slurm_state(const Job& job, const SlurmJobRecord& record);

}  // namespace ppipe::pipeline
