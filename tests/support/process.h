// Running the real ppipe binary from a test: an argument vector, no shell;
// its output captured through files; or started in the background to be
// killed.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ppipe::testing {

struct ProcessResult {
  int exit_code = -1;   // -1 when killed by a signal
  int signal = 0;
  std::string out;
  std::string err;
};

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::filesystem::path& working_dir = {});

// Where and with what a process runs, beyond its arguments.
struct ProcessSetup {
  std::filesystem::path working_dir;                        // empty: this process's
  std::filesystem::path stdin_file = "/dev/null";
  std::vector<std::string> unset;                           // variables removed
  std::vector<std::pair<std::string, std::string>> set;     // variables set
};
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessSetup& setup);

// Starts argv with stdout/stderr to the given files (stdin from
// `stdin_file`); returns the pid. The child gets this process's
// environment without PPIPE_STORE, so a ppipe finds its store from its
// arguments alone unless the test sets one (ProcessSetup::set).
pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& out_file,
                    const std::filesystem::path& err_file,
                    const std::filesystem::path& stdin_file = "/dev/null");
ProcessResult wait_process(pid_t pid, const std::filesystem::path& out_file,
                           const std::filesystem::path& err_file);

}  // namespace ppipe::testing
