#include "tests/support/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/support/temp_dir.h"

extern char** environ;

namespace ppipe::testing {

namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& out_file,
                    const std::filesystem::path& err_file, const std::filesystem::path& stdin_file) {
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (auto& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, stdin_file.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // The test's own PPIPE_STORE would choose the store of every ppipe the
  // tests start (docs/cli.md, "Finding the store"); a test that wants one
  // sets it through ProcessSetup::set.
  std::vector<char*> environment;
  for (char** variable = environ; *variable; ++variable) {
    if (std::string(*variable).rfind("PPIPE_STORE=", 0) != 0) environment.push_back(*variable);
  }
  environment.push_back(nullptr);
  pid_t pid = 0;
  const int rc =
      posix_spawn(&pid, copy[0].c_str(), &actions, nullptr, args.data(), environment.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + copy[0]);
  return pid;
}

ProcessResult wait_process(pid_t pid, const std::filesystem::path& out_file,
                           const std::filesystem::path& err_file) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  ProcessResult result;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.out = slurp(out_file);
  result.err = slurp(err_file);
  return result;
}

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::filesystem::path& working_dir) {
  ProcessSetup setup;
  setup.working_dir = working_dir;
  return run_process(argv, setup);
}

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessSetup& setup) {
  TempDir capture;
  std::vector<std::string> command = argv;
  if (!setup.working_dir.empty() || !setup.unset.empty() || !setup.set.empty()) {
    // posix_spawn has no portable chdir action in glibc 2.36's headers:
    // run through env, which changes directory and the environment and
    // execs (no shell).
    std::vector<std::string> prefix = {"/usr/bin/env"};
    if (!setup.working_dir.empty()) prefix.insert(prefix.end(), {"-C", setup.working_dir.string()});
    for (const auto& name : setup.unset) prefix.insert(prefix.end(), {"-u", name});
    for (const auto& [name, value] : setup.set) prefix.push_back(name + "=" + value);
    command.insert(command.begin(), prefix.begin(), prefix.end());
  }
  const pid_t pid = start_process(command, capture / "out", capture / "err", setup.stdin_file);
  return wait_process(pid, capture / "out", capture / "err");
}

}  // namespace ppipe::testing
