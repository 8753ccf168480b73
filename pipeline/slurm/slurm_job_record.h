// Which Slurm job computes a key, kept in the key's staging folder as
// slurm-job.json (format 1) from before sbatch is called until ppipe has
// collected the job's outcome. A run that finds one re-attaches to the job
// instead of submitting it again, so a killed orchestrator never causes a
// second submission:
//   {"format": 1, "submission": dir, "script": file, "task": N, "log": file}
// The array's id, once sbatch has answered, is written once for all its
// tasks, to SUBMISSION/array-job-id: one flushed file per job, not two.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace ppipe::pipeline {

inline constexpr const char* kSlurmRecordFile = "slurm-job.json";

struct SlurmJobRecord {
  std::filesystem::path submission;  // the submission's folder
  std::filesystem::path script;      // its job script: squeue's command column
  int task = 0;
  std::string array_job_id;  // empty while sbatch's answer is not known
  std::filesystem::path log;

  // "1234_5", or "task 5 of <script>" before the id is known.
  std::string label() const;
};

void write_slurm_record(const std::filesystem::path& job_dir, const SlurmJobRecord& record);
// Nothing when the folder holds no record (or one this ppipe cannot read);
// the array id comes from the submission folder, when it is there.
std::optional<SlurmJobRecord> read_slurm_record(const std::filesystem::path& job_dir);
void write_array_job_id(const std::filesystem::path& submission, const std::string& id);
void remove_slurm_record(const std::filesystem::path& job_dir);

}  // namespace ppipe::pipeline
