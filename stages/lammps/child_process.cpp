#include "stages/lammps/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace ppipe::lammps {

namespace {

ChildExit exit_from_status(int status) {
  ChildExit e;
  if (WIFEXITED(status)) {
    e.exited = true;
    e.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
  }
  return e;
}

// In the child between fork and exec only async-signal-safe calls: report
// the failing step's errno through the pipe and leave.
[[noreturn]] void child_fail(int pipe_fd, int error) {
  (void)!::write(pipe_fd, &error, sizeof error);
  ::_exit(127);
}

}  // namespace

std::string ChildExit::describe() const {
  if (exited) return "exit code " + std::to_string(exit_code);
  return "signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  // Everything the child needs is prepared before fork.
  std::vector<std::string> words = argv;
  std::vector<char*> args;
  for (auto& w : words) args.push_back(w.data());
  args.push_back(nullptr);
  std::vector<std::string> environment;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    bool dropped = false;
    for (const auto& prefix : options.drop_environment_prefixes) {
      if (entry.rfind(prefix, 0) == 0) dropped = true;
    }
    if (!dropped) environment.push_back(entry);
  }
  std::vector<char*> envp;
  for (auto& entry : environment) envp.push_back(entry.data());
  envp.push_back(nullptr);
  const std::string log = options.log_file.string();
  const std::string dir = options.working_dir.string();
  const pid_t parent = ::getpid();

  int status_pipe[2];
  if (::pipe2(status_pipe, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot create a pipe: ") + ::strerror(errno));
  }
  pid_ = ::fork();
  if (pid_ < 0) {
    const int error = errno;
    ::close(status_pipe[0]);
    ::close(status_pipe[1]);
    throw std::runtime_error("cannot start " + argv[0] + ": " + ::strerror(error));
  }
  if (pid_ == 0) {
    ::close(status_pipe[0]);
    if (options.parent_death_signal != 0) {
      if (::prctl(PR_SET_PDEATHSIG, options.parent_death_signal) != 0) {
        child_fail(status_pipe[1], errno);
      }
      if (::getppid() != parent) ::_exit(127);  // the parent is already gone
    }
    // The worker may block signals for its own reasons; the child starts clean.
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int in = ::open("/dev/null", O_RDONLY);
    if (in < 0 || ::dup2(in, STDIN_FILENO) < 0) child_fail(status_pipe[1], errno);
    if (!log.empty()) {
      const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW, 0644);
      if (out < 0 || ::dup2(out, STDOUT_FILENO) < 0 || ::dup2(out, STDERR_FILENO) < 0) {
        child_fail(status_pipe[1], errno);
      }
    }
    if (!dir.empty() && ::chdir(dir.c_str()) != 0) child_fail(status_pipe[1], errno);
    ::execvpe(args[0], args.data(), envp.data());
    child_fail(status_pipe[1], errno);
  }
  ::close(status_pipe[1]);
  int child_error = 0;
  ssize_t got = 0;
  do {
    got = ::read(status_pipe[0], &child_error, sizeof child_error);
  } while (got < 0 && errno == EINTR);
  ::close(status_pipe[0]);
  if (got == static_cast<ssize_t>(sizeof child_error)) {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + ::strerror(child_error));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ <= 0 || exit_) return;
  ::kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline) {
    if (poll()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
}

std::optional<ChildExit> ChildProcess::poll() {
  if (exit_ || pid_ <= 0) return exit_;
  int status = 0;
  const pid_t done = ::waitpid(pid_, &status, WNOHANG);
  if (done == pid_) exit_ = exit_from_status(status);
  return exit_;
}

ChildExit ChildProcess::wait(std::chrono::milliseconds interval,
                             const std::function<void()>& tick) {
  // Short naps first: a child that fails at once is reported at once.
  std::chrono::milliseconds nap(5);
  for (;;) {
    if (auto e = poll()) return *e;
    if (tick) tick();
    std::this_thread::sleep_for(std::min(nap, interval));
    if (nap < interval) nap *= 2;
  }
}

void ChildProcess::send_signal(int signal_number) {
  if (pid_ > 0 && !exit_) ::kill(pid_, signal_number);
}

}  // namespace ppipe::lammps
