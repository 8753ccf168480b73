#include "stages/physics/ensemble_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stages/physics/distribution_quantiles.h"
#include "stages/physics/sampling_statistics.h"

namespace ppipe::physics {
namespace {

void require_interval_input(std::size_t count, double confidence, const char* what) {
  if (count < 2) {
    throw std::invalid_argument(std::string(what) + ": needs at least two values, got " +
                                std::to_string(count));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument(std::string(what) + ": confidence must lie in (0, 1)");
  }
}

}  // namespace

SampleStatistics sample_statistics(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("sample statistics of no values");
  SampleStatistics stats;
  stats.count = values.size();
  stats.min = values.front();
  stats.max = values.front();
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("sample statistics of a non-finite value");
    stats.min = std::min(stats.min, v);
    stats.max = std::max(stats.max, v);
  }
  const double n = static_cast<double>(values.size());
  // The project's one mean and standard deviation (sampling_statistics.h).
  stats.mean = sample_mean(values);
  // Equal values have no spread; sum / n need not reproduce them exactly,
  // and the sum of squares would then be rounding (~1e-15), not 0.
  if (values.size() > 1 && stats.min != stats.max) {
    stats.standard_deviation = sample_standard_deviation(values);
  }
  stats.standard_error = stats.standard_deviation / std::sqrt(n);
  return stats;
}

// (n - 1) s^2 / sigma^2 ~ chi-square(n - 1) for a normal sample (Cochran's
// theorem); the interval inverts its two (1 - c)/2 tails. Thesis Appendix C.2.
Interval standard_deviation_confidence_interval(double standard_deviation, std::size_t count,
                                                double confidence) {
  require_interval_input(count, confidence, "confidence interval of a standard deviation");
  const double dof = static_cast<double>(count - 1);
  const double tail = 0.5 * (1.0 - confidence);
  return {standard_deviation * std::sqrt(dof / chi_square_quantile(1.0 - tail, dof)),
          standard_deviation * std::sqrt(dof / chi_square_quantile(tail, dof))};
}

// (mean - mu) / (s / sqrt(n)) ~ t(n - 1) for a normal sample (Student 1908).
Interval t_interval(double estimate, double standard_error, double degrees_of_freedom,
                    double confidence) {
  const double half_width =
      student_t_quantile(0.5 * (1.0 + confidence), degrees_of_freedom) * standard_error;
  return {estimate - half_width, estimate + half_width};
}

Interval mean_confidence_interval(double mean, double standard_deviation, std::size_t count,
                                  double confidence) {
  require_interval_input(count, confidence, "confidence interval of a mean");
  const double n = static_cast<double>(count);
  return t_interval(mean, standard_deviation / std::sqrt(n), n - 1.0, confidence);
}

}  // namespace ppipe::physics
