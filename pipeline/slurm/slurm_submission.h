// The files of one job array, in a folder of their own below
// STORE/staging/slurm/<campaign job name>/, kept after the run so that a
// person can see what was asked and read each task's log:
//   job.sh      the job script: runs its arguments (the worker), nothing else
//   tasks.txt   the job folder of each array task, one per line (line 1: task 0)
//   task-N.log  Slurm's output file of task N: the worker's output and
//               Slurm's own words about the task (time limit, node failure)
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ppipe::pipeline {

struct SubmissionFiles {
  std::filesystem::path dir;
  std::filesystem::path script;
  std::filesystem::path task_list;
  std::filesystem::path log_pattern;  // task-%a.log, for sbatch --output
  std::filesystem::path task_log(int task) const;
};

// Writes a new submission folder below `submissions_dir` for these job
// folders. Throws if a folder name holds a newline (it could not be one
// line of tasks.txt) or nothing can be written.
SubmissionFiles write_submission(const std::filesystem::path& submissions_dir,
                                 const std::vector<std::filesystem::path>& job_dirs);

// The job folder of `task` in a task list; throws naming the file otherwise.
std::filesystem::path job_dir_of_task(const std::filesystem::path& task_list, int task);

}  // namespace ppipe::pipeline
