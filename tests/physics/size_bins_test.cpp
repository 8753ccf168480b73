// The size-bin rules of stages/physics/size_bins.h: edges by hand, and the
// convergence with the bin count that makes equal-volume bins the default
// (docs/packing-models.md, "Bins of the sample").
#include "stages/physics/size_bins.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "stages/physics/lmpm.h"
#include "stages/physics/lmpm_common_porosity.h"
#include "stages/physics/particle_sampling.h"

namespace ppipe::physics {
namespace {

// By hand: volumes 1, 1, 1, 1, 8 of 12; two shares of 6. After the four
// unit spheres the bin holds 4, 2 short of 6; the d = 2 sphere would
// overshoot by 6, so it opens the second bin.
TEST(SizeBins, EqualVolumeKeepsACoarseParticleOutOfTheFinesBin) {
  const SizeClasses bins =
      size_classes_from_bins({2, 1, 1, 1, 1}, 2, BinRule::EqualVolume, BinDiameter::ArithmeticMean);
  EXPECT_EQ(bins.diameters, std::vector<double>({1.0, 2.0}));
  EXPECT_EQ(bins.particle_counts, std::vector<std::size_t>({4, 1}));
  EXPECT_NEAR(bins.volume_fractions[0], 4.0 / 12.0, 1e-15);
  EXPECT_NEAR(bins.volume_fractions[1], 8.0 / 12.0, 1e-15);
}

// Volumes 1 x 8 and 8 x 1 (d = 1 eight times, d = 2 once): 16 in all, four
// shares of 4. Bins: four unit spheres, four unit spheres, then the d = 2
// sphere alone; the fourth share has nothing left.
TEST(SizeBins, EqualVolumeLeavesOutBinsThatNothingIsLeftFor) {
  std::vector<double> sample(8, 1.0);
  sample.push_back(2.0);
  const SizeClasses bins = size_classes_from_bins(sample, 4, BinRule::EqualVolume);
  EXPECT_EQ(bins.particle_counts, std::vector<std::size_t>({4, 4, 1}));
  EXPECT_EQ(bins.diameters, std::vector<double>({1.0, 1.0, 2.0}));
}

// d = 1, 2, 4, 8 in three bins of equal width ln 2 in ln d: edges at 2 and
// 4, the largest particle in the last bin. D[1,0] of {4, 8} is 6.
TEST(SizeBins, LogDiameterEdgesByHand) {
  const SizeClasses bins = size_classes_from_bins({8, 4, 2, 1}, 3, BinRule::LogDiameter);
  EXPECT_EQ(bins.particle_counts, std::vector<std::size_t>({1, 1, 2}));
  EXPECT_EQ(bins.diameters, std::vector<double>({1.0, 2.0, 6.0}));
  EXPECT_NEAR(bins.volume_fractions[2], (64.0 + 512.0) / (1 + 8 + 64 + 512.0), 1e-15);
}

// d = 1, 1.1 and 10, 10.5 in 4 log bins between 1 and 10.5: the two middle
// bins are empty and left out.
TEST(SizeBins, LogDiameterLeavesOutEmptyBins) {
  const SizeClasses bins = size_classes_from_bins({1, 1.1, 10, 10.5}, 4, BinRule::LogDiameter);
  EXPECT_EQ(bins.particle_counts, std::vector<std::size_t>({2, 2}));
}

TEST(SizeBins, OneSizeIsOneClassUnderEveryRule) {
  for (BinRule rule : {BinRule::LogDiameter, BinRule::EqualVolume, BinRule::EqualCount}) {
    const SizeClasses bins = size_classes_from_bins({3, 3, 3, 3}, 1, rule);
    EXPECT_EQ(bins.diameters, std::vector<double>({3.0})) << bin_rule_name(rule);
    EXPECT_DOUBLE_EQ(bins.volume_fractions[0], 1.0);
  }
  // More log bins than distinct sizes: every particle in the last bin.
  EXPECT_EQ(size_classes_from_bins({3, 3, 3}, 3, BinRule::LogDiameter).particle_counts,
            std::vector<std::size_t>({3}));
}

TEST(SizeBins, RuleNamesRoundTripAndBadInputThrows) {
  for (BinRule rule : {BinRule::LogDiameter, BinRule::EqualVolume, BinRule::EqualCount}) {
    EXPECT_EQ(bin_rule_from_name(bin_rule_name(rule)), rule);
  }
  EXPECT_THROW(bin_rule_from_name("equal"), std::invalid_argument);
  EXPECT_THROW(size_classes_from_bins({1, 2}, 3, BinRule::EqualVolume), std::invalid_argument);
  EXPECT_THROW(size_classes_from_bins({1, 0}, 1, BinRule::LogDiameter), std::invalid_argument);
}

// Thesis Table E.1 (recipes/packing0.yaml) in its mass proportions, 20 000
// particles: the plastic filler (214 um) is 0.4 % of the particles and 47 %
// of the solid volume.
ParticleSample table_e1_sample() {
  auto component = [](double mass_fraction, double density, double mean, double std_dev) {
    ComponentDistribution c;
    c.diameter = lognormal_from_mean_and_std(mean, std_dev);
    c.density_kg_m3 = density;
    c.target_fraction = mass_fraction;
    return c;
  };
  SamplingRequest request;
  request.rule = SamplingRule::MassFractionBalance;
  request.target_count = 20000;
  request.components = {component(0.01, 1291, 16, 4.22), component(0.47, 1562, 214, 2.82),
                        component(0.47, 1539, 68, 5.65), component(0.04, 1585, 41, 2.83),
                        component(0.01, 1092, 12, 2.74)};
  RandomStream stream(2023);
  return sample_particles(request, stream);
}

double binned_phi(const ParticleSample& sample, std::size_t bins, BinRule rule,
                  BinDiameter diameter) {
  const SizeClasses classes = size_classes_from_bins(sample.diameters_um, bins, rule, diameter);
  return CommonPorosityLmpm(classes.diameters, classes.volume_fractions, {})
      .packing_fraction(kLmpmThesisInitialPorosity);
}

// The default (equal-volume bins, D[4,3]) converges: 20, 50 and 200 bins
// agree within 0.005 (measured: 0.7305, 0.7324, 0.7332; 1000 bins 0.7334).
// Equal-count bins, the rule before, moved by 0.08 between 20 and 200 bins
// (0.660 and 0.740): with 200 bins of 100 particles the top bin mixed the
// whole filler with the elastic filler's tail. Guards against a return to
// a rule whose answer depends on the bin count.
TEST(SizeBins, TheDefaultRuleConvergesOnTheTableE1Blend) {
  const ParticleSample sample = table_e1_sample();
  std::vector<double> phi;
  for (std::size_t bins : {20, 50, 200}) {
    phi.push_back(binned_phi(sample, bins, BinRule::EqualVolume, BinDiameter::VolumeWeightedMean));
  }
  const auto [low, high] = std::minmax_element(phi.begin(), phi.end());
  EXPECT_LT(*high - *low, 0.005) << phi[0] << " " << phi[1] << " " << phi[2];
  const double converged =
      binned_phi(sample, 1000, BinRule::EqualVolume, BinDiameter::VolumeWeightedMean);
  EXPECT_NEAR(phi[2], converged, 0.001);

  const double count_20 = binned_phi(sample, 20, BinRule::EqualCount, BinDiameter::ArithmeticMean);
  const double count_200 =
      binned_phi(sample, 200, BinRule::EqualCount, BinDiameter::ArithmeticMean);
  EXPECT_GT(count_200 - count_20, 0.05);
}

}  // namespace
}  // namespace ppipe::physics
