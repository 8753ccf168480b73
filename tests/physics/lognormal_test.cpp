// Eqs. 2.1-2.2 and the random stream behind the sampler.
#include <gtest/gtest.h>

#include <cmath>

#include "stages/physics/lognormal.h"
#include "stages/physics/random_stream.h"

namespace ppipe::physics {
namespace {

TEST(Lognormal, ParametersFromMeanAndStdByHand) {
  // mean 16, std 4.22 (thesis Table E.1 API): sigma^2 = ln(1 + 4.22^2/16^2)
  // = ln(1.06956406) = 0.06725115, mu = ln(16) - sigma^2/2
  // = 2.77258872 - 0.03362557 = 2.73896315.
  const auto p = lognormal_from_mean_and_std(16.0, 4.22);
  EXPECT_NEAR(p.sigma * p.sigma, 0.06725115, 1e-8);
  EXPECT_NEAR(p.mu, 2.73896315, 1e-8);
}

TEST(Lognormal, MomentsInvertTheParameters) {
  for (const auto& [mean, std_dev] : {std::pair{214.0, 2.82}, {68.0, 5.65}, {5.0, 1.0}, {1.0, 1.0}}) {
    const auto p = lognormal_from_mean_and_std(mean, std_dev);
    EXPECT_NEAR(lognormal_mean(p), mean, 1e-12 * mean);
    EXPECT_NEAR(lognormal_std(p), std_dev, 1e-10 * mean);
  }
}

TEST(Lognormal, IntervalProbabilityOfTheMedian) {
  const auto p = lognormal_from_mean_and_std(10.0, 3.0);
  const double median = std::exp(p.mu);
  EXPECT_NEAR(lognormal_interval_probability(p, 0.0, median), 0.5, 1e-12);
  EXPECT_NEAR(lognormal_interval_probability(p, 0.0, INFINITY), 1.0, 1e-15);
}

TEST(RandomStream, SameSeedSameNumbers) {
  RandomStream a(12345), b(12345), c(12346);
  int differing = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.standard_normal();
    EXPECT_EQ(x, b.standard_normal());
    if (x != c.standard_normal()) ++differing;
  }
  // A neighbouring seed gives another sequence (all 100 differ).
  EXPECT_EQ(differing, 100);
  EXPECT_NE(RandomStream(1).uniform01(), RandomStream(2).uniform01());
}

// The numbers themselves, from the separate implementation of the engine
// and both transforms in tests/data/random_stream_reference.py (which first
// checks its engine against the standard's 10000th output of mt19937_64).
// Guards the platform independence the stream promises: the engine, the
// 53-bit conversion (>> 11, 2^-53) and the order in which the polar method
// hands out u and its spare v.
TEST(RandomStream, NumbersMatchAnIndependentImplementation) {
  EXPECT_DOUBLE_EQ(RandomStream(1).uniform01(), 0.13387664401253263);
  EXPECT_DOUBLE_EQ(RandomStream(2).uniform01(), 0.9036040261939943);
  RandomStream a(12345), c(12346);
  const double want_a[4] = {-1.6851782669497068, -1.1784196917749634, 1.8328707475822874,
                            0.5781268474489519};
  const double want_c[4] = {0.0903751786419826, -1.2859300462365368, -1.3093062285996908,
                            2.4338261801510015};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.standard_normal(), want_a[k], 1e-14) << k;
    EXPECT_NEAR(c.standard_normal(), want_c[k], 1e-14) << k;
  }
}

TEST(RandomStream, NormalVariatesHaveUnitMomentsWithinSamplingError) {
  RandomStream stream(7);
  const int n = 200000;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double x = stream.standard_normal();
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(n));                // 4 standard errors
  EXPECT_NEAR(variance, 1.0, 4.0 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace ppipe::physics
