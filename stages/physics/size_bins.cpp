#include "stages/physics/size_bins.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppipe::physics {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

std::vector<double> checked_sorted(const std::vector<double>& particle_diameters,
                                   std::size_t bin_count) {
  const std::size_t n = particle_diameters.size();
  require(bin_count >= 1 && bin_count <= n, "LMPM: cannot cut " + std::to_string(n) +
                                                " particles into " + std::to_string(bin_count) +
                                                " bins");
  for (double d : particle_diameters)
    require(std::isfinite(d) && d > 0.0, "LMPM: particle diameters must be > 0");
  std::vector<double> sorted = particle_diameters;
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

// Accumulates the sorted particles [begin, end) into one class. A sphere's
// volume is (pi/6) d^3; the pi/6 cancels in every ratio.
void add_class(const std::vector<double>& sorted, std::size_t begin, std::size_t end,
               double total_d3, BinDiameter bin_diameter, SizeClasses& classes) {
  if (end <= begin) return;
  double sum_d = 0.0, sum_d3 = 0.0, sum_d4 = 0.0;
  for (std::size_t p = begin; p < end; ++p) {
    const double d = sorted[p];
    sum_d += d;
    sum_d3 += d * d * d;
    sum_d4 += d * d * d * d;
  }
  const double count = static_cast<double>(end - begin);
  classes.diameters.push_back(bin_diameter == BinDiameter::ArithmeticMean ? sum_d / count
                                                                          : sum_d4 / sum_d3);
  classes.volume_fractions.push_back(sum_d3 / total_d3);
  classes.particle_counts.push_back(end - begin);
}

double total_d3(const std::vector<double>& sorted) {
  double total = 0.0;
  for (double d : sorted) total += d * d * d;
  return total;
}

SizeClasses equal_count(const std::vector<double>& sorted, std::size_t k, BinDiameter diameter) {
  const std::size_t n = sorted.size();
  const double total = total_d3(sorted);
  SizeClasses classes;
  for (std::size_t b = 0; b < k; ++b) {
    add_class(sorted, b * n / k, (b + 1) * n / k, total, diameter, classes);
  }
  return classes;
}

SizeClasses log_diameter(const std::vector<double>& sorted, std::size_t k, BinDiameter diameter) {
  const double total = total_d3(sorted);
  const double log_min = std::log(sorted.front());
  const double log_width = (std::log(sorted.back()) - log_min) / static_cast<double>(k);
  SizeClasses classes;
  std::size_t begin = 0;
  for (std::size_t b = 0; b < k && begin < sorted.size(); ++b) {
    std::size_t end = sorted.size();  // the last bin takes the largest particle itself
    if (b + 1 < k) {
      const double upper = std::exp(log_min + static_cast<double>(b + 1) * log_width);
      end = static_cast<std::size_t>(
          std::lower_bound(sorted.begin() + static_cast<std::ptrdiff_t>(begin), sorted.end(),
                           upper) -
          sorted.begin());
    }
    add_class(sorted, begin, end, total, diameter, classes);
    begin = end;
  }
  return classes;
}

SizeClasses equal_volume(const std::vector<double>& sorted, std::size_t k, BinDiameter diameter) {
  const double total = total_d3(sorted);
  SizeClasses classes;
  std::size_t begin = 0;
  double cumulative = 0.0;
  for (std::size_t b = 1; b <= k && begin < sorted.size(); ++b) {
    // The bin ends where the cumulative volume comes closest to b/k of the
    // total: a particle whose volume would overshoot that mark by more than
    // the bin falls short of it opens the next bin instead (so a coarse
    // particle larger than a whole share is a bin of its own, not the tail
    // of a bin of fines).
    const double share_end = total * static_cast<double>(b) / static_cast<double>(k);
    std::size_t end = begin;
    while (end < sorted.size()) {
      const double volume = sorted[end] * sorted[end] * sorted[end];
      if (end > begin && cumulative + volume - share_end > share_end - cumulative) break;
      cumulative += volume;
      ++end;
      if (cumulative >= share_end) break;
    }
    if (b == k) end = sorted.size();
    add_class(sorted, begin, end, total, diameter, classes);
    begin = end;
  }
  return classes;
}

}  // namespace

BinRule bin_rule_from_name(const std::string& name) {
  if (name == "log_diameter") return BinRule::LogDiameter;
  if (name == "equal_count") return BinRule::EqualCount;
  if (name == "equal_volume") return BinRule::EqualVolume;
  throw std::invalid_argument("unknown bin rule " + name);
}

const char* bin_rule_name(BinRule rule) {
  switch (rule) {
    case BinRule::LogDiameter: return "log_diameter";
    case BinRule::EqualCount: return "equal_count";
    case BinRule::EqualVolume: return "equal_volume";
  }
  return "?";
}

SizeClasses size_classes_from_bins(const std::vector<double>& particle_diameters,
                                   std::size_t bin_count, BinRule rule,
                                   BinDiameter bin_diameter) {
  const std::vector<double> sorted = checked_sorted(particle_diameters, bin_count);
  switch (rule) {
    case BinRule::LogDiameter: return log_diameter(sorted, bin_count, bin_diameter);
    case BinRule::EqualCount: return equal_count(sorted, bin_count, bin_diameter);
    case BinRule::EqualVolume: return equal_volume(sorted, bin_count, bin_diameter);
  }
  throw std::invalid_argument("unknown bin rule");
}

SizeClasses size_classes_from_equal_count_bins(const std::vector<double>& particle_diameters,
                                               std::size_t bin_count, BinDiameter bin_diameter) {
  return size_classes_from_bins(particle_diameters, bin_count, BinRule::EqualCount, bin_diameter);
}

}  // namespace ppipe::physics
