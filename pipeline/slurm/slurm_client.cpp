#include "pipeline/slurm/slurm_client.h"

#include <sstream>

namespace ppipe::pipeline {

// Array job id, task index, state, reason, nodes, and the command (the
// script's path) last: it is the one field that may itself hold a '|'.
const char* const kSqueueFormat = "%F|%K|%T|%r|%N|%o";

std::vector<std::string> sbatch_arguments(const ArraySubmission& s) {
  std::vector<std::string> args = {
      "--parsable",
      "--job-name=" + s.job_name,
      "--array=0-" + std::to_string(s.tasks - 1),
      "--output=" + s.log_pattern.string(),
      "--ntasks=" + std::to_string(s.resources.tasks),
      "--cpus-per-task=" + std::to_string(s.resources.cpus),
      "--mem=" + std::to_string(s.resources.memory_mb) + "M",
      "--time=" + std::to_string(s.resources.time_minutes),
      // ppipe retries itself, after it has seen what happened; Slurm's own
      // requeue would rerun the task behind its back under the same id.
      "--no-requeue",
      // The worker needs SLURM_CONF, PATH and the pinned LAMMPS driver's
      // location from the environment the campaign was started in.
      "--export=ALL",
  };
  if (!s.partition.empty()) args.push_back("--partition=" + s.partition);
  if (!s.account.empty()) args.push_back("--account=" + s.account);
  if (!s.qos.empty()) args.push_back("--qos=" + s.qos);
  args.insert(args.end(), s.extra_options.begin(), s.extra_options.end());
  args.push_back(s.script.string());
  args.insert(args.end(), s.script_arguments.begin(), s.script_arguments.end());
  return args;
}

std::vector<SlurmTaskState> parse_squeue_listing(const std::string& text) {
  std::vector<SlurmTaskState> tasks;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (int i = 0; i < 5; ++i) {
      const std::size_t bar = line.find('|', start);
      if (bar == std::string::npos) break;
      fields.push_back(line.substr(start, bar - start));
      start = bar + 1;
    }
    if (fields.size() != 5) continue;
    fields.push_back(line.substr(start));
    SlurmTaskState task;
    task.array_job_id = fields[0];
    try {
      std::size_t used = 0;
      task.task = std::stoi(fields[1], &used);
      if (used != fields[1].size()) continue;
    } catch (const std::exception&) {
      continue;  // not an array task ("N/A"), or a range still folded
    }
    task.state = fields[2];
    task.reason = fields[3];
    task.nodes = fields[4];
    task.command = fields[5];
    tasks.push_back(std::move(task));
  }
  return tasks;
}

}  // namespace ppipe::pipeline
