#include "pipeline/sweep_size.h"

#include <fmt/format.h>

#include <limits>
#include <string>

namespace ppipe::pipeline {

namespace {

// Saturating: a few axes of a few thousand values each overflow 64 bits.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) {
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a * b;
}

std::string count_text(std::uint64_t n) {
  return n == std::numeric_limits<std::uint64_t>::max() ? "more than 2^64" : std::to_string(n);
}

}  // namespace

void check_sweep_size(const Sweep& sweep, const SourceLocation& sweep_location) {
  std::uint64_t grid = 1;
  std::uint64_t running = 1;
  SourceLocation offending = sweep_location;
  bool over = false;
  const auto step = [&](std::uint64_t factor, const SourceLocation& where) {
    running = times(running, factor);
    if (!over && running > kMaxScenes) {
      over = true;
      offending = where;
    }
  };
  for (const auto& axis : sweep.grid) {
    grid = times(grid, axis.values.size());
    step(axis.values.size(), axis.location);
  }
  const std::uint64_t zip = sweep.zip.empty() ? 1 : sweep.zip.front().values.size();
  if (!sweep.zip.empty()) step(zip, sweep.zip.front().location);
  const auto replicates = static_cast<std::uint64_t>(sweep.replicates);
  step(replicates, sweep.replicates_location.line > 0 ? sweep.replicates_location
                                                      : sweep_location);
  if (!over) return;
  throw RecipeError(offending,
                    fmt::format("the sweep makes {} scenes ({} grid points x {} zip rows x {} "
                                "replicates); at most {}",
                                count_text(running), count_text(grid), zip, replicates,
                                kMaxScenes));
}

}  // namespace ppipe::pipeline
