// Lognormal particle size distributions (thesis Sec. 2.1.1).
#pragma once

#include <cstdint>

#include "stages/physics/random_stream.h"

namespace ppipe::physics {

// Parameters (mu, sigma) of ln(d) ~ Normal(mu, sigma^2).
struct LognormalParameters {
  double mu = 0.0;
  double sigma = 0.0;
};

// Eqs. 2.1-2.2: the lognormal whose diameter has mean `mean` and standard
// deviation `std_dev` (both in the same length unit):
//   mu = ln(mean^2 / sqrt(mean^2 + std^2)),  sigma^2 = ln(1 + std^2/mean^2).
LognormalParameters lognormal_from_mean_and_std(double mean, double std_dev);

// Mean and standard deviation of a lognormal variate: the inverse of the
// above, E[d] = exp(mu + sigma^2/2), Var[d] = (exp(sigma^2) - 1) E[d]^2.
double lognormal_mean(const LognormalParameters& p);
double lognormal_std(const LognormalParameters& p);

// k-th raw moment E[d^k] = exp(k mu + k^2 sigma^2 / 2).
double lognormal_raw_moment(const LognormalParameters& p, double k);

// Rejections one draw may take: an interval of probability 1e-6 or more
// (what sampling accepts) is missed that often with probability e^-100, while a
// draw that can never succeed (NaN parameters, an empty interval) ends in
// a second or so instead of spinning forever.
inline constexpr std::uint64_t kMaxDrawAttempts = 100'000'000;

// One draw, restricted to [lower, upper] by rejection (pass 0 and +inf for
// no truncation). Throws std::invalid_argument after kMaxDrawAttempts
// rejections.
double draw_lognormal(RandomStream& stream, const LognormalParameters& p, double lower,
                      double upper);

// Probability that a draw falls in [lower, upper].
double lognormal_interval_probability(const LognormalParameters& p, double lower, double upper);

}  // namespace ppipe::physics
