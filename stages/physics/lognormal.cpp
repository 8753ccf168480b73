#include "stages/physics/lognormal.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ppipe::physics {

LognormalParameters lognormal_from_mean_and_std(double mean, double std_dev) {
  // Eq. 2.1 and Eq. 2.2.
  const double variance_ratio = (std_dev * std_dev) / (mean * mean);
  LognormalParameters p;
  p.mu = std::log(mean * mean / std::sqrt(mean * mean + std_dev * std_dev));
  p.sigma = std::sqrt(std::log1p(variance_ratio));
  return p;
}

double lognormal_mean(const LognormalParameters& p) {
  return std::exp(p.mu + 0.5 * p.sigma * p.sigma);
}

double lognormal_std(const LognormalParameters& p) {
  return lognormal_mean(p) * std::sqrt(std::expm1(p.sigma * p.sigma));
}

double lognormal_raw_moment(const LognormalParameters& p, double k) {
  return std::exp(k * p.mu + 0.5 * k * k * p.sigma * p.sigma);
}

double draw_lognormal(RandomStream& stream, const LognormalParameters& p, double lower,
                      double upper) {
  for (std::uint64_t attempt = 0; attempt < kMaxDrawAttempts; ++attempt) {
    const double d = std::exp(p.mu + p.sigma * stream.standard_normal());
    if (d >= lower && d <= upper) return d;
  }
  throw std::invalid_argument(
      "no diameter in [" + std::to_string(lower) + ", " + std::to_string(upper) + "] um in " +
      std::to_string(kMaxDrawAttempts) + " draws of the lognormal (mu " + std::to_string(p.mu) +
      ", sigma " + std::to_string(p.sigma) + "): the truncation interval holds (almost) none "
      "of the distribution");
}

double lognormal_interval_probability(const LognormalParameters& p, double lower, double upper) {
  auto cdf = [&](double x) {
    if (x <= 0) return 0.0;
    if (std::isinf(x)) return 1.0;
    if (p.sigma == 0) return std::log(x) >= p.mu ? 1.0 : 0.0;
    return 0.5 * std::erfc(-(std::log(x) - p.mu) / (p.sigma * std::sqrt(2.0)));
  };
  return cdf(upper) - cdf(lower);
}

}  // namespace ppipe::physics
