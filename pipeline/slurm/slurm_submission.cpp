#include "pipeline/slurm/slurm_submission.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include "store/atomic_dir.h"
#include "store/exclusive_file.h"

namespace fs = std::filesystem;

namespace ppipe::pipeline {

namespace {

// No recipe value reaches this text: what a task runs arrives as the
// script's arguments, one argument vector from ppipe to sbatch to here.
constexpr const char* kJobScript =
    "#!/bin/sh\n"
    "# A job array of ppipe stage jobs. sbatch passes the worker command as\n"
    "# this script's arguments; the worker reads its job folder from line\n"
    "# SLURM_ARRAY_TASK_ID + 1 of tasks.txt beside this file.\n"
    "exec \"$@\"\n";

std::string new_submission_name() {
  static std::atomic<int> counter{0};
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return fmt::format("{}-{}-{}", std::chrono::duration_cast<std::chrono::milliseconds>(now).count(),
                     ::getpid(), counter++);
}

}  // namespace

fs::path SubmissionFiles::task_log(int task) const {
  return dir / fmt::format("task-{}.log", task);
}

SubmissionFiles write_submission(const fs::path& submissions_dir,
                                 const std::vector<fs::path>& job_dirs) {
  std::string tasks;
  for (const auto& dir : job_dirs) {
    const std::string line = dir.string();
    if (line.find('\n') != std::string::npos) {
      throw std::runtime_error("a job folder's name holds a newline: " + line);
    }
    tasks += line + "\n";
  }
  fs::create_directories(submissions_dir);
  SubmissionFiles files;
  files.dir = submissions_dir / new_submission_name();
  store::make_real_directory(files.dir);
  files.script = files.dir / "job.sh";
  files.task_list = files.dir / "tasks.txt";
  files.log_pattern = files.dir / "task-%a.log";
  store::write_file_atomic(files.task_list, tasks);
  store::write_file_atomic(files.script, kJobScript);
  ::chmod(files.script.c_str(), 0755);
  return files;
}

fs::path job_dir_of_task(const fs::path& task_list, int task) {
  std::ifstream in(task_list);
  if (!in) throw std::runtime_error("cannot read the task list " + task_list.string());
  std::string line;
  for (int i = 0; std::getline(in, line); ++i) {
    if (i == task) return line;
  }
  throw std::runtime_error(fmt::format("the task list {} has no task {}", task_list.string(), task));
}

}  // namespace ppipe::pipeline
