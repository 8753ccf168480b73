// What a running campaign prints. On a terminal, one status line rewritten
// in place: "[12/340] 5m02s, ETA 41m: compress scene 7 (N=2000, rep 3)
// step 1.2e6 | place scene 9 (...)", every running stage with its latest
// progress. In a log or pipe, one line per finished stage, and a heartbeat
// line naming the running stages and their latest step whenever nothing
// was printed for a minute, so the log of an hours-long run is never
// silent. Failures get a line of their own on stderr, starting with
// FAILED. The clock is injected, so tests can move time on.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ppipe::pipeline {

// The state of a run, as the status line and the heartbeat show it.
struct ProgressView {
  std::size_t finished = 0;
  std::size_t total = 0;
  std::vector<std::string> running;  // "place scene 1 (phi0=0.05, rep 1) placed 100/604"
  double elapsed_seconds = 0.0;
  std::optional<double> eta_seconds;  // unknown until each kind of stage has a recorded cost
};

// "0.4 s", "42 s", "5m02s", "3h07m".
std::string format_duration(double seconds);

class StatusPrinter {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  // smart_terminal: rewrite one line with \r (a TTY); quiet: failures only.
  // `err` takes the FAILED lines; `heartbeat`: the longest silence in a log.
  StatusPrinter(std::FILE* out, bool smart_terminal, bool quiet = false, std::FILE* err = stderr,
                Clock clock = std::chrono::steady_clock::now,
                std::chrono::seconds heartbeat = std::chrono::seconds(60));
  static StatusPrinter for_stdout(bool quiet = false);

  std::chrono::steady_clock::time_point now() const { return clock_(); }

  void info(const std::string& line);
  // Whether progress() would print now: a caller can skip building the
  // view (reading every running stage's progress file) when not.
  bool wants_progress() const;
  void progress(const ProgressView& view);
  void finished(std::size_t finished, std::size_t total, const std::string& description,
                double seconds);
  void failure(const std::string& description, const std::string& message);
  void done();  // ends the status line

 private:
  void clear_line();
  void printed_line();  // a line went to the log: the heartbeat waits a minute again
  std::FILE* out_;
  std::FILE* err_;
  bool smart_;
  bool quiet_;
  Clock clock_;
  std::chrono::seconds heartbeat_;
  std::chrono::steady_clock::time_point last_line_;
  bool line_open_ = false;
};

}  // namespace ppipe::pipeline
