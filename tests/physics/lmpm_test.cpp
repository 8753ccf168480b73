// The linear mixing packing model against numbers known independently of
// stages/physics/lmpm.cpp: exact limits (monosized, Furnas, ideal mixing),
// calculations by hand shown below, and values printed by the separate
// implementation tests/data/lmpm_reference.py (12 digits).
#include "stages/physics/lmpm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace ppipe::physics {
namespace {

double phi(const std::vector<double>& d, const std::vector<double>& x, double n0) {
  return lmpm_packing_fraction(d, x, n0).packing_fraction;
}

// --- Interaction functions --------------------------------------------------

TEST(LmpmInteractionFunctions, FillingAndOccupationRunFromOneToZero) {
  EXPECT_DOUBLE_EQ(lmpm_filling_function(0.0), 1.0);
  EXPECT_DOUBLE_EQ(lmpm_occupation_function(0.0), 1.0);
  EXPECT_DOUBLE_EQ(lmpm_filling_function(1.0), 0.0);
  EXPECT_DOUBLE_EQ(lmpm_occupation_function(1.0), 0.0);
  // a(0.1) = 0.9^3.3 + 0.28 * 0.9^2.7,  b(0.1) = 0.9^2 + 0.04 * 0.9^3.7
  EXPECT_NEAR(lmpm_filling_function(0.1), 0.916992917, 1e-9);
  EXPECT_NEAR(lmpm_occupation_function(0.1), 0.837086774, 1e-9);
}

// Both size polynomials must be ~0 at the cut-off (the thesis's printed
// +22.197 r^3 in d makes its polynomial 18.07 there), and c, d are zero
// above it.
TEST(LmpmInteractionFunctions, MixingFunctionsVanishAtTheCutoff) {
  for (double rho0 : {0.55, 0.639, 0.70}) {
    EXPECT_NEAR(lmpm_mixing_function_c(kLmpmInteractionCutoffRatio, rho0), 0.0, 2e-4) << rho0;
    EXPECT_NEAR(lmpm_mixing_function_d(kLmpmInteractionCutoffRatio, rho0), 0.0, 5e-3) << rho0;
    EXPECT_EQ(lmpm_mixing_function_c(0.7411, rho0), 0.0);
    EXPECT_EQ(lmpm_mixing_function_d(0.7411, rho0), 0.0);
    EXPECT_EQ(lmpm_mixing_function_c(1.0, rho0), 0.0);
  }
}

// c and d take the packing density rho0 = 1 - n0. With rho0 = 0.639:
//   c(0.5) = 10.288 * 10^(-1.4566 * 0.639) * (-0.2809875) = -0.33904
//   d(0.5) = 0.818604 * (-0.078450) = -0.064220
// Reading the argument as the porosity 0.361 would give c(0.5) = -0.8614.
TEST(LmpmInteractionFunctions, MixingFunctionsTakeThePackingDensity) {
  EXPECT_NEAR(lmpm_mixing_function_c(0.5, 0.639), -0.339039701, 1e-9);
  EXPECT_NEAR(lmpm_mixing_function_d(0.5, 0.639), -0.064220252, 1e-9);
  EXPECT_NEAR(lmpm_mixing_function_c(0.1, 0.6), -1.290119923, 1e-9);
  EXPECT_NEAR(lmpm_mixing_function_d(0.2, 0.6), -0.546890546, 1e-9);
}

// --- Exact limits -----------------------------------------------------------

TEST(LmpmLimits, MonosizedGivesOneMinusInitialPorosity) {
  for (double n0 : {0.30, 0.361, 0.45}) {
    const LmpmResult one = lmpm_packing_fraction({7.0}, {1.0}, n0);
    EXPECT_NEAR(one.packing_fraction, 1.0 - n0, 1e-15);
    EXPECT_NEAR(one.porosity, n0, 1e-15);
    EXPECT_EQ(one.controlling_class, 0u);
    // Two classes of one size are one class: r = 1, no interaction.
    EXPECT_NEAR(phi({3.0, 3.0}, {0.4, 0.6}, n0), 1.0 - n0, 1e-15);
  }
}

// Furnas: as r -> 0 the fines vanish into the coarse voids and the coarse
// particles are embedded whole in the fine packing, V_1 = X_1 / (1 - n0) and
// V_2 = X_1 + X_2 / (1 - n0). They cross at X_1 = 1 / (1 + n0), where
// phi = 1 - n0^2, the densest binary packing.
TEST(LmpmLimits, BinaryWithVanishingSizeRatioReachesTheFurnasLimit) {
  for (double n0 : {0.30, 0.361, 0.42}) {
    const double optimum = 1.0 / (1.0 + n0);
    const double r = 1e-6;
    const LmpmResult at = lmpm_packing_fraction({1.0, r}, {optimum, 1.0 - optimum}, n0);
    EXPECT_NEAR(at.packing_fraction, 1.0 - n0 * n0, 1e-5) << n0;
    EXPECT_NEAR(*at.partial_specific_volumes[0], *at.partial_specific_volumes[1], 1e-5);
    for (double shift : {-0.02, 0.02})
      EXPECT_LT(phi({1.0, r}, {optimum + shift, 1.0 - optimum - shift}, n0), at.packing_fraction);
  }
}

// Above r = 0.741 every pair mixes ideally: V = sum_j X_j / (1 - n0_j).
// By hand, X = (0.5, 0.5), n0 = (0.3, 0.4): V = 0.5/0.7 + 0.5/0.6 = 1.547619,
// phi = 0.646154.
TEST(LmpmLimits, AboveTheCutoffSpecificVolumesMixLinearly) {
  const LmpmResult binary = lmpm_packing_fraction({1.0, 0.8}, {0.5, 0.5}, {0.3, 0.4});
  EXPECT_NEAR(binary.specific_volume, 0.5 / 0.7 + 0.5 / 0.6, 1e-14);
  EXPECT_NEAR(binary.packing_fraction, 0.6461538461538461, 1e-14);
  for (double x1 : {0.1, 0.5, 0.9}) {
    const std::vector<double> x = {x1, (1.0 - x1) / 2.0, (1.0 - x1) / 2.0};
    EXPECT_NEAR(phi({1.0, 0.9, 0.8}, x, 0.361), 0.639, 1e-14) << x1;
    const double v = x[0] / 0.65 + x[1] / 0.62 + x[2] / 0.6;
    EXPECT_NEAR(lmpm_packing_fraction({1.0, 0.9, 0.8}, x, {0.35, 0.38, 0.40}).packing_fraction,
                1.0 / v, 1e-14);
  }
}

// The fitted polynomials are not exactly zero at r = 0.741 (c's is 1e-4,
// d's 3.2e-3 at rho0 = 0.639), so V jumps by at most
// max_x x (1 - x) (1e-4 + 3.2e-3 |2x - 1|) = 3.3e-4 there, phi by phi^2 times
// that, 1.4e-4. With the thesis's printed d the jump would reach 0.3.
TEST(LmpmLimits, ContinuousAtTheInteractionCutoff) {
  for (double x1 : {0.1, 0.2113, 0.3, 0.5, 0.7, 0.7887, 0.9}) {
    const double below = phi({1.0, kLmpmInteractionCutoffRatio}, {x1, 1.0 - x1}, 0.361);
    const double above = phi({1.0, kLmpmInteractionCutoffRatio + 1e-9}, {x1, 1.0 - x1}, 0.361);
    EXPECT_NEAR(below, above, 1.5e-4) << x1;
  }
}

// --- Reference mixtures -----------------------------------------------------

// By hand: d = (10, 1), X = (0.7, 0.3), n0 = 0.4, V_j = 5/3. r = 0.1 < r_c,
// so each class is its own controlling mixture.
//   a(0.1) = 0.916993, b(0.1) = 0.837087
//   V_1 = 5/3 * 0.7 + 5/3 * (1 - 0.916993) * 0.3           = 1.208170
//   V_2 = (5/3 - 2/3 * 0.837087) * 0.7 + 5/3 * 0.3          = 1.276026
//   phi = 1 / max = 0.783683, the fines control.
TEST(LmpmReference, BinaryBelowTheCriticalEntranceRatio) {
  const LmpmResult result = lmpm_packing_fraction({10.0, 1.0}, {0.7, 0.3}, 0.4);
  EXPECT_NEAR(*result.partial_specific_volumes[0], 1.208170208393, 1e-11);
  EXPECT_NEAR(*result.partial_specific_volumes[1], 1.276026172365, 1e-11);
  EXPECT_NEAR(result.packing_fraction, 0.783682985238, 1e-11);
  EXPECT_EQ(result.controlling_class, 1u);
  EXPECT_EQ(result.controlling_mixture, std::vector<std::size_t>({1}));
}

// tests/data/lmpm_reference.py, cases critical_ratio_*: a binary blend with
// size ratio just below, at and just above the critical entrance ratio
// r_c = 0.154. Below it the fines fill the coarse skeleton (own controlling
// mixtures, the fines control); from r_c on (ratio >= r_c) the two classes
// form one mixture with c and d terms, a jump of 0.0148 in phi. Guards the
// value of kLmpmCriticalEntranceRatio (0.15 puts 0.152 inside the mixture:
// phi = 0.774757) and the >= of the mixture rule (> drops the 0.154 case
// into the unmixed branch).
TEST(LmpmReference, BinaryJustBelowTheCriticalEntranceRatio) {
  const LmpmResult result = lmpm_packing_fraction({1.0, 0.152}, {0.7, 0.3}, 0.361);
  EXPECT_NEAR(*result.partial_specific_volumes[0], 1.164446366543, 1e-11);
  EXPECT_NEAR(*result.partial_specific_volumes[1], 1.267503273145, 1e-11);
  EXPECT_NEAR(result.packing_fraction, 0.788952597747, 1e-11);
  EXPECT_EQ(result.controlling_class, 1u);
  EXPECT_EQ(result.controlling_mixture, std::vector<std::size_t>({1}));
}

TEST(LmpmReference, BinaryAtTheCriticalEntranceRatio) {
  const LmpmResult result = lmpm_packing_fraction({1.0, 0.154}, {0.7, 0.3}, 0.361);
  EXPECT_NEAR(*result.partial_specific_volumes[0], 1.291752260522, 1e-11);
  EXPECT_NEAR(*result.partial_specific_volumes[1], 1.291752260522, 1e-11);
  EXPECT_NEAR(result.packing_fraction, 0.774142248914, 1e-11);
  EXPECT_EQ(result.controlling_class, 0u);  // a tie goes to the coarsest class
  EXPECT_EQ(result.controlling_mixture, std::vector<std::size_t>({0, 1}));
}

TEST(LmpmReference, BinaryJustAboveTheCriticalEntranceRatio) {
  const LmpmResult result = lmpm_packing_fraction({1.0, 0.156}, {0.7, 0.3}, 0.361);
  EXPECT_NEAR(result.specific_volume, 1.292783371998, 1e-11);
  EXPECT_NEAR(result.packing_fraction, 0.773524800566, 1e-11);
  EXPECT_EQ(result.controlling_mixture, std::vector<std::size_t>({0, 1}));
}

TEST(LmpmReference, TheCriticalEntranceRatioIsTheYuStandishValue) {
  // 2/sqrt(3) - 1 = 0.1547, rounded down to 0.154 by Yu & Standish (1991).
  EXPECT_EQ(kLmpmCriticalEntranceRatio, 0.154);
}

// By hand: d = (2, 1), X = (0.7, 0.3), n0 = 0.361: one mixture, rho0 = 0.639.
//   V_mix = 1/0.639 + 0.7 * 0.3 * (c(0.5) + d(0.5) * (0.7 - 0.3))
//         = 1.564945 + 0.21 * (-0.339040 - 0.064220 * 0.4) = 1.488352
//   phi = 0.671884
TEST(LmpmReference, BinaryMixture) {
  const LmpmResult result = lmpm_packing_fraction({2.0, 1.0}, {0.7, 0.3}, 0.361);
  EXPECT_NEAR(result.specific_volume, 1.488352388593, 1e-11);
  EXPECT_NEAR(result.packing_fraction, 0.671883895013, 1e-11);
  EXPECT_EQ(result.controlling_mixture, std::vector<std::size_t>({0, 1}));
}

// tests/data/lmpm_reference.py: n0 per class, so rho0 = 1 / V0 with
// V0 = 0.6 / 0.64 + 0.4 / 0.58.
TEST(LmpmReference, BinaryMixtureWithOneInitialPorosityPerClass) {
  const LmpmResult result = lmpm_packing_fraction({2.0, 1.0}, {0.6, 0.4}, {0.36, 0.42});
  EXPECT_NEAR(result.packing_fraction, 0.651168790868, 1e-11);
}

// By hand: d = (10, 5, 1), X = (0.5, 0.3, 0.2), n0 = 0.4, so V_j = 5/3 and
// rho0 = 0.6 in every mixture. Ratios 0.5 and 0.2 are above r_c, 0.1 below:
// each class has a different controlling mixture.
//   c(0.5) = -0.386419  d(0.5) = -0.066005
//   c(0.2) = -1.103549  d(0.2) = -0.546891
//   c(0.1) = -1.290120  d(0.1) = -0.738943
//   a(0.1) =  0.916993  b(0.1) =  0.837087
// i = 10: mixture {10, 5}, Y = 0.8, x = (0.625, 0.375); 1 fills its voids.
//   V_mix = 5/3 + 0.234375 * (-0.386419 - 0.066005 * 0.25) = 1.572233
//   V_1   = 1.572233 * 0.8 + 5/3 * (1 - 0.916993) * 0.2   = 1.285455
// i = 5: mixture {10, 5, 1}, Y = 1.
//   V_2 = 5/3 + 0.15 * (-0.386419 - 0.066005 * 0.2)
//             + 0.10 * (-1.290120 - 0.738943 * 0.3)
//             + 0.06 * (-1.103549 - 0.546891 * 0.1)         = 1.386049
// i = 1: mixture {5, 1}, Y = 0.5, x = (0.6, 0.4); 10 is embedded in it.
//   V_mix = 5/3 + 0.24 * (-1.103549 - 0.546891 * 0.2)       = 1.375564
//   V_3   = (5/3 - 2/3 * 0.837087) * 0.5 + 1.375564 * 0.5   = 1.242086
// phi = 1 / 1.386049 = 0.721475, controlled by the middle class.
TEST(LmpmReference, TernaryWithThreeDifferentControllingMixtures) {
  const LmpmResult result = lmpm_packing_fraction({10.0, 5.0, 1.0}, {0.5, 0.3, 0.2}, 0.4);
  EXPECT_NEAR(*result.partial_specific_volumes[0], 1.285454885441, 1e-11);
  EXPECT_NEAR(*result.partial_specific_volumes[1], 1.386049170412, 1e-11);
  EXPECT_NEAR(*result.partial_specific_volumes[2], 1.242086502317, 1e-11);
  EXPECT_NEAR(result.packing_fraction, 0.721475126097, 1e-11);
  EXPECT_EQ(result.controlling_class, 1u);
  EXPECT_EQ(result.controlling_mixture, std::vector<std::size_t>({0, 1, 2}));
}

// tests/data/lmpm_reference.py.
TEST(LmpmReference, TernaryWithOneInitialPorosityPerClass) {
  const LmpmResult result =
      lmpm_packing_fraction({10.0, 5.0, 1.0}, {0.5, 0.3, 0.2}, {0.38, 0.40, 0.45});
  EXPECT_NEAR(*result.partial_specific_volumes[0], 1.264052736959, 1e-11);
  EXPECT_NEAR(*result.partial_specific_volumes[1], 1.388402597759, 1e-11);
  EXPECT_NEAR(*result.partial_specific_volumes[2], 1.258147144248, 1e-11);
  EXPECT_NEAR(result.packing_fraction, 0.720252181618, 1e-11);
}

// tests/data/lmpm_reference.py. A coarse pair (r = 0.6) controls and the
// fines (r = 0.05, 0.083) fill it: the one case here where the choice of the
// unmixed classes' specific volume changes phi.
TEST(LmpmReference, CoarsePairWithFinesUnderBothUnmixedVolumeChoices) {
  const std::vector<double> d = {10.0, 6.0, 0.5};
  const std::vector<double> x = {0.45, 0.45, 0.10};
  const LmpmResult own = lmpm_packing_fraction(d, x, 0.361);
  EXPECT_NEAR(*own.partial_specific_volumes[0], 1.375582936518, 1e-11);
  EXPECT_NEAR(*own.partial_specific_volumes[1], 1.380479452515, 1e-11);
  EXPECT_NEAR(*own.partial_specific_volumes[2], 1.111539772487, 1e-11);
  EXPECT_NEAR(own.packing_fraction, 0.724386008193, 1e-11);
  EXPECT_EQ(own.controlling_class, 1u);
  EXPECT_EQ(own.controlling_mixture, std::vector<std::size_t>({0, 1}));

  LmpmOptions scripts;
  scripts.unmixed_volume = UnmixedVolume::ControllingMixture;
  const LmpmResult mixture = lmpm_packing_fraction(d, x, 0.361, scripts);
  EXPECT_NEAR(*mixture.partial_specific_volumes[1], 1.380203369989, 1e-11);
  EXPECT_NEAR(mixture.packing_fraction, 0.724530907361, 1e-11);
}

// tests/data/lmpm_reference.py: the five classes of thesis Table E.1 at their
// mean diameters (um), mass fractions taken as volume fractions, n0 = 0.361.
TEST(LmpmReference, ThesisPackingZeroFiveClasses) {
  const LmpmResult result = lmpm_packing_fraction(
      {214.0, 68.0, 41.0, 16.0, 12.0}, {0.47, 0.47, 0.04, 0.01, 0.01}, kLmpmThesisInitialPorosity);
  const std::vector<double> expected = {1.345845391731, 1.353445221884, 1.353445221884,
                                        1.299365559706, 1.291234806340};
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(*result.partial_specific_volumes[i], expected[i], 1e-11) << i;
  EXPECT_NEAR(result.packing_fraction, 0.738855170369, 1e-11);
  EXPECT_EQ(result.controlling_class, 1u);  // a tie with class 2; the coarser is named
  EXPECT_EQ(result.controlling_mixture, std::vector<std::size_t>({0, 1, 2, 3, 4}));
}

// --- Structure --------------------------------------------------------------

TEST(LmpmStructure, InputOrderDoesNotMatter) {
  const std::vector<double> d = {214.0, 68.0, 41.0, 16.0, 12.0};
  const std::vector<double> x = {0.47, 0.47, 0.04, 0.01, 0.01};
  const std::vector<double> n0 = {0.36, 0.37, 0.38, 0.39, 0.40};
  const LmpmResult reference = lmpm_packing_fraction(d, x, n0);
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  int permutations = 0;
  do {
    std::vector<double> pd, px, pn;
    for (std::size_t k : order) {
      pd.push_back(d[k]);
      px.push_back(x[k]);
      pn.push_back(n0[k]);
    }
    const LmpmResult permuted = lmpm_packing_fraction(pd, px, pn);
    EXPECT_NEAR(permuted.packing_fraction, reference.packing_fraction, 1e-13);
    EXPECT_EQ(order[permuted.controlling_class], reference.controlling_class);
    for (std::size_t p = 0; p < order.size(); ++p)
      EXPECT_NEAR(*permuted.partial_specific_volumes[p],
                  *reference.partial_specific_volumes[order[p]], 1e-13);
    ++permutations;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(permutations, 120);
}

// A class of zero fraction must not open a mixture of its own: here d = 3
// would pair 10 with 1 (r = 0.1) in the mixture {10, 5, 3, 1}.
TEST(LmpmStructure, ZeroFractionClassesAreSkipped) {
  const LmpmResult without = lmpm_packing_fraction({10.0, 5.0, 1.0}, {0.5, 0.3, 0.2}, 0.4);
  const LmpmResult with = lmpm_packing_fraction({10.0, 3.0, 5.0, 1.0}, {0.5, 0.0, 0.3, 0.2}, 0.4);
  EXPECT_DOUBLE_EQ(with.packing_fraction, without.packing_fraction);
  EXPECT_FALSE(with.partial_specific_volumes[1].has_value());
  EXPECT_EQ(with.controlling_class, 2u);
  EXPECT_EQ(with.controlling_mixture, std::vector<std::size_t>({0, 2, 3}));
}

// A property of the model, kept visible: a class of vanishing fraction
// between two classes that do not interact (r = 0.1 < r_c) still opens a
// candidate mixture {10, 3, 1} that pairs them through c and d, so phi jumps
// from 0.783683 (X_3 = 0) to 0.749811 (X_3 -> 0+). tests/data/lmpm_reference.py.
TEST(LmpmStructure, AVanishingBridgingClassStillOpensAMixture) {
  const LmpmResult bridged =
      lmpm_packing_fraction({10.0, 3.0, 1.0}, {0.7, 1e-12, 0.3 - 1e-12}, 0.4);
  EXPECT_NEAR(bridged.packing_fraction, 0.749810515250, 1e-10);
  EXPECT_EQ(bridged.controlling_class, 1u);
  EXPECT_NEAR(phi({10.0, 3.0, 1.0}, {0.7, 0.0, 0.3}, 0.4), 0.783682985238, 1e-11);
}

TEST(LmpmStructure, FractionsOffByRoundingAreAccepted) {
  EXPECT_NEAR(phi({2.0, 1.0}, {0.7 + 4e-7, 0.3}, 0.361), 0.671883895013, 1e-6);
}

TEST(LmpmStructure, BadInputIsRejected) {
  EXPECT_THROW(lmpm_packing_fraction({}, {}, 0.36), std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({1.0, 2.0}, {1.0}, 0.36), std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({1.0, 2.0}, {0.5, 0.5}, std::vector<double>{0.36}),
               std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({-1.0, 2.0}, {0.5, 0.5}, 0.36), std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({0.0, 2.0}, {0.5, 0.5}, 0.36), std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({1.0, 2.0}, {0.5, 0.49}, 0.36), std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({1.0, 2.0}, {1.1, -0.1}, 0.36), std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({1.0, 2.0}, {0.5, 0.5}, 1.0), std::invalid_argument);
  EXPECT_THROW(lmpm_packing_fraction({1.0, 2.0}, {0.5, 0.5}, 0.0), std::invalid_argument);
}

// --- Inputs -----------------------------------------------------------------

// By hand: equal masses of densities 1000 and 3000 occupy volumes 3 : 1.
TEST(LmpmInputs, VolumeFractionsFromMassFractions) {
  const std::vector<double> x = volume_fractions_from_mass_fractions({0.5, 0.5}, {1000.0, 3000.0});
  EXPECT_NEAR(x[0], 0.75, 1e-15);
  EXPECT_NEAR(x[1], 0.25, 1e-15);
  // Thesis Table E.1 (mass %, kg/m3): 47 % at 1562 is 0.464039 of the volume.
  const std::vector<double> blend = volume_fractions_from_mass_fractions(
      {0.47, 0.47, 0.04, 0.01, 0.01}, {1562.0, 1539.0, 1585.0, 1291.0, 1092.0});
  EXPECT_NEAR(blend[0], 0.464038599502, 1e-11);
  EXPECT_NEAR(std::accumulate(blend.begin(), blend.end(), 0.0), 1.0, 1e-15);
  EXPECT_THROW(volume_fractions_from_mass_fractions({0.5, 0.5}, {1000.0}), std::invalid_argument);
  EXPECT_THROW(volume_fractions_from_mass_fractions({0.5, 0.5}, {1000.0, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(volume_fractions_from_mass_fractions({0.0, 0.0}, {1.0, 1.0}), std::invalid_argument);
}

// By hand: two particles each of d = 1, 2, 3 in three bins; volumes
// 2 : 16 : 54 of 72.
TEST(LmpmInputs, EqualCountBinsOfASample) {
  const SizeClasses bins = size_classes_from_equal_count_bins({3, 1, 2, 3, 1, 2}, 3);
  EXPECT_EQ(bins.diameters, std::vector<double>({1.0, 2.0, 3.0}));
  EXPECT_EQ(bins.particle_counts, std::vector<std::size_t>({2, 2, 2}));
  EXPECT_NEAR(bins.volume_fractions[0], 2.0 / 72.0, 1e-15);
  EXPECT_NEAR(bins.volume_fractions[1], 16.0 / 72.0, 1e-15);
  EXPECT_NEAR(bins.volume_fractions[2], 54.0 / 72.0, 1e-15);
}

TEST(LmpmInputs, BinCountsDifferByAtMostOne) {
  const SizeClasses bins = size_classes_from_equal_count_bins({1, 2, 3, 4, 5, 6, 7}, 3);
  EXPECT_EQ(bins.particle_counts, std::vector<std::size_t>({2, 2, 3}));
  EXPECT_EQ(bins.diameters, std::vector<double>({1.5, 3.5, 6.0}));
}

// A bin {1, 2}: arithmetic mean 1.5, D[4,3] = (1 + 16) / (1 + 8) = 17/9.
TEST(LmpmInputs, BinDiameterRules) {
  EXPECT_DOUBLE_EQ(size_classes_from_equal_count_bins({2, 1}, 1).diameters[0], 1.5);
  EXPECT_DOUBLE_EQ(
      size_classes_from_equal_count_bins({2, 1}, 1, BinDiameter::VolumeWeightedMean).diameters[0],
      17.0 / 9.0);
  EXPECT_THROW(size_classes_from_equal_count_bins({1, 2}, 3), std::invalid_argument);
  EXPECT_THROW(size_classes_from_equal_count_bins({1, 2}, 0), std::invalid_argument);
  EXPECT_THROW(size_classes_from_equal_count_bins({1, -2}, 1), std::invalid_argument);
}

// Ten particles of d = 1 and ten of d = 10 in two bins are the binary blend
// X = (10, 10000) / 10010.
TEST(LmpmInputs, BinsFeedTheModel) {
  std::vector<double> sample(10, 10.0);
  sample.insert(sample.end(), 10, 1.0);
  const SizeClasses bins = size_classes_from_equal_count_bins(sample, 2);
  EXPECT_EQ(bins.diameters, std::vector<double>({1.0, 10.0}));
  EXPECT_NEAR(bins.volume_fractions[0], 10.0 / 10010.0, 1e-15);
  EXPECT_DOUBLE_EQ(
      lmpm_packing_fraction(bins.diameters, bins.volume_fractions, 0.361).packing_fraction,
      lmpm_packing_fraction({10.0, 1.0}, {10000.0 / 10010.0, 10.0 / 10010.0}, 0.361)
          .packing_fraction);
}

}  // namespace
}  // namespace ppipe::physics
