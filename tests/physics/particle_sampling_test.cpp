// Appendix B.3 mass-fraction balancing and exact number fractions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "stages/physics/particle_sampling.h"

namespace ppipe::physics {
namespace {

ComponentDistribution component(double mean, double std_dev, double density, double fraction) {
  ComponentDistribution c;
  c.diameter = lognormal_from_mean_and_std(mean, std_dev);
  c.density_kg_m3 = density;
  c.target_fraction = fraction;
  return c;
}

// Thesis Table E.1 (packing 0).
SamplingRequest packing0(double tolerance) {
  SamplingRequest r;
  r.components = {component(16, 4.22, 1291, 0.01), component(214, 2.82, 1562, 0.47),
                  component(68, 5.65, 1539, 0.47), component(41, 2.83, 1585, 0.04),
                  component(12, 2.74, 1092, 0.01)};
  r.relative_tolerance = tolerance;
  return r;
}

TEST(MassFractionBalance, EveryComponentWithinTheTolerance) {
  RandomStream stream(1);
  const auto request = packing0(1e-2);
  const auto sample = sample_particles(request, stream);
  ASSERT_TRUE(sample.tolerance_reached);
  for (std::size_t k = 0; k < request.components.size(); ++k) {
    const double target = request.components[k].target_fraction;
    EXPECT_LT(std::abs(sample.mass_fraction_per_component[k] - target) / target, 1e-2) << k;
  }
  // The independent recomputation of the mass fractions from the diameters.
  std::vector<double> mass(5, 0.0);
  double total = 0;
  for (std::size_t i = 0; i < sample.diameters_um.size(); ++i) {
    const auto k = static_cast<std::size_t>(sample.components[i]);
    const double m = request.components[k].density_kg_m3 * std::pow(sample.diameters_um[i], 3);
    mass[k] += m;
    total += m;
  }
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(mass[k] / total, sample.mass_fraction_per_component[k], 1e-12);
  }
}

TEST(MassFractionBalance, TighterToleranceNeedsMoreParticles) {
  RandomStream a(3), b(3);
  const auto loose = sample_particles(packing0(1e-2), a);
  const auto tight = sample_particles(packing0(1e-3), b);
  EXPECT_GT(tight.diameters_um.size(), 2 * loose.diameters_um.size());
}

TEST(MassFractionBalance, TargetCountDrawsExactlyThatMany) {
  RandomStream stream(4);
  auto request = packing0(1e-3);
  request.target_count = 777;
  EXPECT_EQ(sample_particles(request, stream).diameters_um.size(), 777u);
}

TEST(MassFractionBalance, LogMomentsMatchTheRequestedLognormal) {
  // One component: every draw comes from it, so ln d ~ N(mu, sigma^2).
  SamplingRequest request;
  request.components = {component(15, 1, 1000, 1.0)};
  request.target_count = 20000;
  RandomStream stream(5);
  const auto sample = sample_particles(request, stream);
  double sum = 0, sum_sq = 0;
  for (double d : sample.diameters_um) {
    sum += std::log(d);
    sum_sq += std::log(d) * std::log(d);
  }
  const double n = static_cast<double>(sample.diameters_um.size());
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  const auto p = request.components[0].diameter;
  EXPECT_NEAR(mean, p.mu, 4 * p.sigma / std::sqrt(n));
  EXPECT_NEAR(variance, p.sigma * p.sigma, 4 * p.sigma * p.sigma * std::sqrt(2 / n));
}

TEST(MassFractionBalance, SameSeedSameDiameters) {
  RandomStream a(9), b(9), c(10);
  const auto x = sample_particles(packing0(1e-2), a);
  const auto y = sample_particles(packing0(1e-2), b);
  const auto z = sample_particles(packing0(1e-2), c);
  EXPECT_EQ(x.diameters_um, y.diameters_um);
  EXPECT_EQ(x.components, y.components);
  EXPECT_NE(x.diameters_um, z.diameters_um);
}

TEST(MassFractionBalance, ZeroFractionComponentIsNeverDrawn) {
  auto request = packing0(1e-2);
  request.components[0].target_fraction = 0.0;
  request.components[4].target_fraction = 0.02;
  RandomStream stream(2);
  const auto sample = sample_particles(request, stream);
  EXPECT_EQ(sample.count_per_component[0], 0u);
  EXPECT_TRUE(sample.tolerance_reached);
}

TEST(Truncation, DrawsStayInsideTheLimits) {
  SamplingRequest request;
  auto c = component(10, 5, 1000, 1.0);
  c.lower_um = 8;
  c.upper_um = 12;
  request.components = {c};
  request.target_count = 5000;
  RandomStream stream(6);
  const auto sample = sample_particles(request, stream);
  const auto [lo, hi] = std::minmax_element(sample.diameters_um.begin(), sample.diameters_um.end());
  EXPECT_GE(*lo, 8.0);
  EXPECT_LE(*hi, 12.0);
}

TEST(Truncation, IntervalWithoutMassIsRefused) {
  SamplingRequest request;
  auto c = component(10, 1, 1000, 1.0);
  c.lower_um = 1000;
  request.components = {c};
  request.target_count = 10;
  RandomStream stream(1);
  EXPECT_THROW(sample_particles(request, stream), std::invalid_argument);
}

TEST(NumberFraction, EqualModesGetEqualCounts) {
  // Sec. 4.2: bimodal, equal numbers of particles in both modes.
  SamplingRequest request;
  request.rule = SamplingRule::NumberFraction;
  request.components = {component(5, 1, 1000, 0.5), component(15, 1, 1000, 0.5)};
  request.target_count = 501;
  RandomStream stream(8);
  const auto sample = sample_particles(request, stream);
  EXPECT_EQ(sample.count_per_component[0] + sample.count_per_component[1], 501u);
  EXPECT_EQ(sample.count_per_component[0], 251u);  // the tie goes to the first
}

TEST(SplitCount, LargestRemainderSumsExactly) {
  EXPECT_EQ(split_count(10, {0.5, 0.5}), (std::vector<std::uint64_t>{5, 5}));
  EXPECT_EQ(split_count(10, {1.0 / 3, 1.0 / 3, 1.0 / 3}), (std::vector<std::uint64_t>{4, 3, 3}));
  EXPECT_EQ(split_count(7, {0.1, 0.6, 0.3}), (std::vector<std::uint64_t>{1, 4, 2}));
}

}  // namespace
}  // namespace ppipe::physics

namespace ppipe::physics {
namespace {

// What the sampling promises with 2500 particles of component 1 fixed and
// tolerance 1e-3: every mass M_k = (w_k / w_1) M_1 within a relative 2e-3
// (two fractions, each within 1e-3). With E[d^3] = m^3 (1 + cv^2)^3 for a
// lognormal of mean m and coefficient of variation cv, the expected count is
//   E[N_k] = 2500 (w_k / w_1) rho_1 E[d_1^3] / (rho_k E[d_k^3])
// = 125917, 2500, 77510, 29409, 370688. N_k fluctuates through the sample
// means of d^3: relative sd sigma_k = sqrt(c_1^2 / 2500 + c_k^2 / E[N_k]),
// c_k = sqrt(exp(9 s_k^2) - 1) the cv of d_k^3 (at most 0.0027, component 0).
// So |N_k / E[N_k] - 1| < 2e-3 + 5 sigma_k (<= 1.6 %). Table E.6 is one
// such sample of the thesis: its counts lie within 0.52 % of E[N_k], so the
// sample is within 2.2 % of the table; 2.5 % is asserted.
// Polydispersity d_max / d_min: the largest diameter is that of 2500 draws
// of component 1, the smallest that of 370688 draws of component 4 (and
// 125917 of component 0). Their order-statistic distributions,
// P(min <= x) = 1 - prod_k (1 - F_k(x))^N_k and P(max <= x) = prod_k F_k(x)^N_k,
// put min in [2.66, 4.74] and max in [221.5, 230.9] with probability
// 1 - 1e-5 each, so d_max / d_min in [46.7, 86.8] (median 54.4; the
// table's 53 inside). Guards the fixed count, the balancing against it and
// the lognormal parameters of each component.
TEST(MassFractionBalance, FixedCountReproducesTableE6) {
  // Thesis Table E.6, packing 0: 2500 plastic-filler particles, tolerance
  // 1e-3: 125362 / 2500 / 77108 / 29291 / 370101 particles (604362 in all),
  // polydispersity 53.
  auto request = packing0(1e-3);
  request.components[1].fixed_count = 2500;
  RandomStream stream(17);
  const auto sample = sample_particles(request, stream);
  ASSERT_TRUE(sample.tolerance_reached);
  EXPECT_EQ(sample.count_per_component[1], 2500u);
  const double mean[] = {16, 214, 68, 41, 12}, sd[] = {4.22, 2.82, 5.65, 2.83, 2.74};
  const double rho[] = {1291, 1562, 1539, 1585, 1092}, w[] = {0.01, 0.47, 0.47, 0.04, 0.01};
  auto third_moment = [&](std::size_t k) {
    const double cv2 = sd[k] * sd[k] / (mean[k] * mean[k]);
    return std::pow(mean[k], 3) * std::pow(1 + cv2, 3);
  };
  auto cv_of_cube = [&](std::size_t k) {
    const double s2 = std::log(1 + sd[k] * sd[k] / (mean[k] * mean[k]));
    return std::sqrt(std::exp(9 * s2) - 1);
  };
  const double table[] = {125362, 2500, 77108, 29291, 370101};
  for (std::size_t k = 0; k < 5; ++k) {
    const double expected = 2500 * (w[k] / w[1]) * rho[1] * third_moment(1) /
                            (rho[k] * third_moment(k));
    const double sigma = std::sqrt(cv_of_cube(1) * cv_of_cube(1) / 2500 +
                                   cv_of_cube(k) * cv_of_cube(k) / expected);
    const double n = static_cast<double>(sample.count_per_component[k]);
    EXPECT_LT(std::abs(n / expected - 1), 2e-3 + 5 * sigma) << k;
    EXPECT_LT(std::abs(table[k] / expected - 1), 0.0053) << k;  // the table's own scatter
    EXPECT_LT(std::abs(n / table[k] - 1), 0.025) << k;
  }
  const auto [lo, hi] = std::minmax_element(sample.diameters_um.begin(), sample.diameters_um.end());
  EXPECT_GT(*lo, 2.66);
  EXPECT_LT(*lo, 4.74);
  EXPECT_GT(*hi, 221.5);
  EXPECT_LT(*hi, 230.9);
  EXPECT_GT(*hi / *lo, 46.7);
  EXPECT_LT(*hi / *lo, 86.8);
}

TEST(MassFractionBalance, TooSmallFixedCountIsRefused) {
  auto request = packing0(1e-6);
  request.components[1].fixed_count = 1;
  RandomStream stream(18);
  EXPECT_THROW(sample_particles(request, stream), std::invalid_argument);
}

}  // namespace
}  // namespace ppipe::physics
