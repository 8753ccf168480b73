#include "pipeline/status_printer.h"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>

namespace ppipe::pipeline {

namespace {

std::size_t terminal_width(std::FILE* out) {
  winsize size{};
  if (::ioctl(fileno(out), TIOCGWINSZ, &size) == 0 && size.ws_col > 10) return size.ws_col;
  return 80;
}

// "[3/9] 1m05s, ETA 2m10s" (ETA left out while unknown).
std::string progress_head(const ProgressView& view) {
  std::string head = fmt::format("[{}/{}] {}", view.finished, view.total,
                                 format_duration(view.elapsed_seconds));
  if (view.eta_seconds) head += ", ETA " + format_duration(*view.eta_seconds);
  return head;
}

}  // namespace

std::string format_duration(double seconds) {
  if (!(seconds >= 0)) seconds = 0;
  if (seconds < 10) return fmt::format("{:.1f} s", seconds);
  const auto whole = static_cast<long long>(std::llround(seconds));
  if (whole < 60) return fmt::format("{} s", whole);
  if (whole < 3600) return fmt::format("{}m{:02}s", whole / 60, whole % 60);
  return fmt::format("{}h{:02}m", whole / 3600, whole % 3600 / 60);
}

StatusPrinter::StatusPrinter(std::FILE* out, bool smart_terminal, bool quiet, std::FILE* err,
                             Clock clock, std::chrono::seconds heartbeat)
    : out_(out),
      err_(err),
      smart_(smart_terminal),
      quiet_(quiet),
      clock_(std::move(clock)),
      heartbeat_(heartbeat),
      last_line_(clock_()) {}

StatusPrinter StatusPrinter::for_stdout(bool quiet) {
  const char* term = std::getenv("TERM");
  const bool smart = ::isatty(STDOUT_FILENO) && term && std::string(term) != "dumb";
  return StatusPrinter(stdout, smart, quiet);
}

void StatusPrinter::clear_line() {
  if (line_open_) {
    std::fputs("\r\x1b[K", out_);
    line_open_ = false;
  }
}

void StatusPrinter::printed_line() { last_line_ = clock_(); }

void StatusPrinter::info(const std::string& line) {
  if (quiet_) return;
  clear_line();
  std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
  printed_line();
}

bool StatusPrinter::wants_progress() const {
  if (quiet_) return false;
  return smart_ || clock_() - last_line_ >= heartbeat_;
}

void StatusPrinter::progress(const ProgressView& view) {
  if (!wants_progress()) return;
  std::string running;
  for (const auto& stage : view.running) running += (running.empty() ? "" : " | ") + stage;
  if (smart_) {
    std::string line = progress_head(view) + (running.empty() ? "" : ": " + running);
    const std::size_t width = terminal_width(out_);
    if (line.size() >= width) line = line.substr(0, width - 4) + "...";
    std::fprintf(out_, "\r%s\x1b[K", line.c_str());
    std::fflush(out_);
    line_open_ = true;
    return;
  }
  std::fprintf(out_, "%s; running: %s\n", progress_head(view).c_str(),
               running.empty() ? "nothing (waiting for a lock or a slot)" : running.c_str());
  std::fflush(out_);
  printed_line();
}

void StatusPrinter::finished(std::size_t finished, std::size_t total,
                             const std::string& description, double seconds) {
  if (quiet_) return;
  if (smart_) return;  // the status line shows the count; progress() redraws it
  std::fprintf(out_, "[%zu/%zu] %s (%.1f s)\n", finished, total, description.c_str(), seconds);
  std::fflush(out_);
  printed_line();
}

void StatusPrinter::failure(const std::string& description, const std::string& message) {
  clear_line();
  std::fflush(out_);
  std::fprintf(err_, "FAILED: %s: %s\n", description.c_str(), message.c_str());
  std::fflush(err_);
}

void StatusPrinter::done() {
  if (line_open_) {
    std::fputs("\n", out_);
    line_open_ = false;
  }
  std::fflush(out_);
}

}  // namespace ppipe::pipeline
