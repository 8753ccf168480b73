// The program that turns a figure's script into its PNG and SVG. The
// report writes the script and the data beside each figure and hands the
// script to a PlotProgram; tests can put a fake in its place to assert on
// the scripts without starting anything.
#pragma once

#include <filesystem>
#include <string>

namespace ppipe::report {

class PlotProgram {
 public:
  virtual ~PlotProgram() = default;
  // Runs `script` with `working_dir` as the current folder (the script
  // names its data and outputs relative to it). Throws std::runtime_error
  // with the program's own message when it fails.
  virtual void run(const std::filesystem::path& script,
                   const std::filesystem::path& working_dir) = 0;
};

// gnuplot (Debian package gnuplot-nox: its pngcairo and svg terminals),
// started with posix_spawnp and an argument vector, never through a shell.
// Its standard error goes to a temporary file that is read on failure and
// removed. A warning (gnuplot exits 0 but says e.g. that a data file has no
// valid points) is a failure too: it means an empty panel.
class GnuplotProgram final : public PlotProgram {
 public:
  explicit GnuplotProgram(std::string executable = "gnuplot") : executable_(std::move(executable)) {}
  void run(const std::filesystem::path& script, const std::filesystem::path& working_dir) override;

 private:
  std::string executable_;
};

}  // namespace ppipe::report
