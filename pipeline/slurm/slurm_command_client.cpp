#include "pipeline/slurm/slurm_command_client.h"

#include <fmt/format.h>

#include "pipeline/slurm/command_runner.h"

namespace ppipe::pipeline {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

// What went wrong, in one line: the tool's own message if it gave one.
std::string refusal(const std::string& tool, const CommandResult& result,
                    std::chrono::seconds timeout) {
  if (result.timed_out) return fmt::format("{} did not answer within {} s", tool, timeout.count());
  std::string message = trimmed(result.err);
  const auto newline = message.find('\n');
  if (newline != std::string::npos) message = message.substr(0, newline);
  if (message.empty()) message = fmt::format("exit code {}", result.exit_code);
  // The tools name themselves ("sbatch: error: ..."), as does a failed
  // start ("cannot start sbatch"); once is enough.
  if (message.find(tool) != std::string::npos) return message;
  return tool + ": " + message;
}

}  // namespace

void SlurmCommandClient::check_reachable() {
  const CommandResult version = run_command({"sbatch", "--version"}, timeout_);
  if (version.exit_code != 0) throw SlurmError(refusal("sbatch", version, timeout_));
  const CommandResult ping = run_command({"squeue", "--noheader", "--me", "--format=%i"}, timeout_);
  if (ping.exit_code != 0) throw SlurmError(refusal("squeue", ping, timeout_));
}

std::string SlurmCommandClient::submit(const ArraySubmission& submission) {
  std::vector<std::string> argv = {"sbatch"};
  const auto args = sbatch_arguments(submission);
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandResult result = run_command(argv, timeout_);
  if (result.exit_code != 0) throw SlurmError(refusal("sbatch", result, timeout_));
  // --parsable prints "id" or "id;cluster".
  const std::string answer = trimmed(result.out);
  const std::string id = answer.substr(0, answer.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw SlurmError("sbatch printed no job id: '" + answer + "'");
  }
  return id;
}

std::vector<SlurmTaskState> SlurmCommandClient::list_jobs(const std::string& job_name) {
  // -r: one line per array task, pending ones too; -t all: finished tasks
  // while the controller remembers them (MinJobAge); --me: this user's only.
  const CommandResult result =
      run_command({"squeue", "--noheader", "--array", "--states=all", "--me",
                   "--name=" + job_name, "--format=" + std::string(kSqueueFormat)},
                  timeout_);
  if (result.exit_code != 0) throw SlurmError(refusal("squeue", result, timeout_));
  return parse_squeue_listing(result.out);
}

void SlurmCommandClient::cancel(const std::vector<std::string>& array_job_ids) {
  if (array_job_ids.empty()) return;
  std::vector<std::string> argv = {"scancel"};
  argv.insert(argv.end(), array_job_ids.begin(), array_job_ids.end());
  const CommandResult result = run_command(argv, timeout_);
  if (result.exit_code != 0) throw SlurmError(refusal("scancel", result, timeout_));
}

}  // namespace ppipe::pipeline
