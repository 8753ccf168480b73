// Running a command with an argument vector and collecting what it says,
// within a time limit: for the scheduler's command-line tools.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace ppipe::pipeline {

struct CommandResult {
  int exit_code = -1;  // -1: killed (by the time limit or a signal), or could not start
  bool timed_out = false;
  std::string out;
  std::string err;
};

// Runs argv[0] (searched in PATH) with stdin from /dev/null; kills its
// process group when `timeout` passes.
CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

}  // namespace ppipe::pipeline
