#include "stages/physics/lmpm.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace ppipe::physics {
namespace {

// The fractions must sum to 1 within this; what is left is rounding, which
// is removed by rescaling.
constexpr double kFractionSumTolerance = 1e-6;

// One class of nonzero fraction, in the model's own order (decreasing
// diameter, as Yu & Standish number their components).
struct ModelClass {
  double diameter;
  double volume_fraction;
  double specific_volume;  // V_j = 1 / (1 - n0_j), thesis Sec. 2.5.2
  std::size_t input_index;
};

// Size ratio of two classes, small over large: thesis Sec. 2.5.2, r_ij.
double size_ratio(double diameter_a, double diameter_b) {
  return std::min(diameter_a, diameter_b) / std::max(diameter_a, diameter_b);
}

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

void validate(const std::vector<double>& diameters, const std::vector<double>& volume_fractions,
              const std::vector<double>& initial_porosities, const LmpmOptions& options) {
  require(!diameters.empty(), "LMPM: no size classes");
  require(volume_fractions.size() == diameters.size(),
          "LMPM: " + std::to_string(diameters.size()) + " diameters but " +
              std::to_string(volume_fractions.size()) + " volume fractions");
  require(initial_porosities.size() == diameters.size(),
          "LMPM: " + std::to_string(diameters.size()) + " diameters but " +
              std::to_string(initial_porosities.size()) + " initial porosities");
  double sum = 0.0;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const std::string which = " of class " + std::to_string(i);
    require(std::isfinite(diameters[i]) && diameters[i] > 0.0,
            "LMPM: diameter" + which + " must be > 0");
    require(std::isfinite(volume_fractions[i]) && volume_fractions[i] >= 0.0,
            "LMPM: volume fraction" + which + " must be >= 0");
    require(std::isfinite(initial_porosities[i]) && initial_porosities[i] > 0.0 &&
                initial_porosities[i] < 1.0,
            "LMPM: initial porosity" + which + " must lie in (0, 1)");
    sum += volume_fractions[i];
  }
  require(std::abs(sum - 1.0) <= kFractionSumTolerance,
          fmt::format("LMPM: volume fractions sum to {:.9g}, not 1", sum));
  require(options.critical_entrance_ratio > 0.0 && options.critical_entrance_ratio < 1.0,
          "LMPM: critical entrance ratio must lie in (0, 1)");
}

// The classes of nonzero fraction, fractions rescaled to sum to exactly 1,
// sorted by decreasing diameter (ties keep input order).
std::vector<ModelClass> model_classes(const std::vector<double>& diameters,
                                      const std::vector<double>& volume_fractions,
                                      const std::vector<double>& initial_porosities) {
  const double sum = std::accumulate(volume_fractions.begin(), volume_fractions.end(), 0.0);
  std::vector<ModelClass> classes;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    // A class of zero fraction would still open candidate mixtures of its
    // own (and pair its neighbours through c, d), so it must not take part.
    if (volume_fractions[i] <= 0.0) continue;
    classes.push_back(
        {diameters[i], volume_fractions[i] / sum, 1.0 / (1.0 - initial_porosities[i]), i});
  }
  std::stable_sort(classes.begin(), classes.end(), [](const ModelClass& a, const ModelClass& b) {
    return a.diameter > b.diameter;
  });
  return classes;
}

// The controlling mixture of class i: the classes n..m whose size ratio to i
// is at least r_c. Frings et al. (2008), thesis Eqs. 2.21-2.22. Sorted by
// decreasing diameter this is one contiguous range around i.
struct IndexRange {
  std::size_t first;  // n
  std::size_t last;   // m, inclusive
};

IndexRange controlling_mixture(const std::vector<ModelClass>& classes, std::size_t i,
                               double critical_ratio) {
  IndexRange range{i, i};
  while (range.first > 0 &&
         size_ratio(classes[i].diameter, classes[range.first - 1].diameter) >= critical_ratio)
    --range.first;
  while (range.last + 1 < classes.size() &&
         size_ratio(classes[i].diameter, classes[range.last + 1].diameter) >= critical_ratio)
    ++range.last;
  return range;
}

// Specific volume of the controlling mixture n..m, Yu & Standish (1991):
//   V_mix = V0 + sum_{j<k} x_j x_k [c(r_jk, rho0) + d(r_jk, rho0) (x_j - x_k)],
//   V0 = sum_j x_j V_j, rho0 = 1 / V0, x_j = X_j / Y, Y = sum_{n..m} X_j,
// with j the coarser of each pair. Thesis Sec. 2.5.2, e_i^mix and v_0^mix,
// there printed without the 1/Y of the first term.
double mixture_specific_volume(const std::vector<ModelClass>& classes, IndexRange range,
                               double mixture_fraction) {
  double ideal_volume = 0.0;  // V0: the mixture if its classes did not interact
  for (std::size_t j = range.first; j <= range.last; ++j)
    ideal_volume += classes[j].volume_fraction / mixture_fraction * classes[j].specific_volume;
  const double packing_density = 1.0 / ideal_volume;  // rho0 = 1 - n0^mix
  double excess_volume = 0.0;
  for (std::size_t j = range.first; j < range.last; ++j) {
    const double x_coarse = classes[j].volume_fraction / mixture_fraction;
    for (std::size_t k = j + 1; k <= range.last; ++k) {
      const double x_fine = classes[k].volume_fraction / mixture_fraction;
      const double r = size_ratio(classes[j].diameter, classes[k].diameter);
      excess_volume += x_coarse * x_fine *
                       (lmpm_mixing_function_c(r, packing_density) +
                        lmpm_mixing_function_d(r, packing_density) * (x_coarse - x_fine));
    }
  }
  return ideal_volume + excess_volume;
}

// Candidate specific volume of the whole blend when the mixture of class i
// controls the packing, Yu & Standish (1991) / Frings et al. (2008); thesis
// Sec. 2.5.2, e_i^*:
//   V_i = sum_{j<n} [V_j - (V_j - 1) b(r_ij)] X_j      coarser, occupation
//       + V_mix * sum_{j=n..m} X_j                     controlling mixture
//       + sum_{j>m} V_j [1 - a(r_ij)] X_j              finer, filling
struct Candidate {
  double specific_volume;
  IndexRange mixture;
};

Candidate candidate_for_class(const std::vector<ModelClass>& classes, std::size_t i,
                              const LmpmOptions& options) {
  const IndexRange mixture = controlling_mixture(classes, i, options.critical_entrance_ratio);
  double mixture_fraction = 0.0;
  for (std::size_t j = mixture.first; j <= mixture.last; ++j)
    mixture_fraction += classes[j].volume_fraction;
  const double mixture_volume = mixture_specific_volume(classes, mixture, mixture_fraction);

  auto unmixed_volume = [&](std::size_t j) {
    return options.unmixed_volume == UnmixedVolume::OwnClass ? classes[j].specific_volume
                                                             : mixture_volume;
  };
  double total = mixture_volume * mixture_fraction;
  for (std::size_t j = 0; j < mixture.first; ++j) {
    const double v = unmixed_volume(j);
    const double r = size_ratio(classes[i].diameter, classes[j].diameter);
    total += (v - (v - 1.0) * lmpm_occupation_function(r)) * classes[j].volume_fraction;
  }
  for (std::size_t j = mixture.last + 1; j < classes.size(); ++j) {
    const double r = size_ratio(classes[i].diameter, classes[j].diameter);
    total += unmixed_volume(j) * (1.0 - lmpm_filling_function(r)) * classes[j].volume_fraction;
  }
  return {total, mixture};
}

}  // namespace

// Yu & Standish (1991), fitted to binary data, restated by Yu, Zou &
// Standish (1996); thesis Appendix D, a(r_ij):
//   a(r) = (1 - r)^3.3 + 2.8 r (1 - r)^2.7
double lmpm_filling_function(double r) {
  return std::pow(1.0 - r, 3.3) + 2.8 * r * std::pow(1.0 - r, 2.7);
}

// Yu & Standish (1991), Yu, Zou & Standish (1996); thesis Appendix D, b(r_ij):
//   b(r) = (1 - r)^2.0 + 0.4 r (1 - r)^3.7
double lmpm_occupation_function(double r) {
  return std::pow(1.0 - r, 2.0) + 0.4 * r * std::pow(1.0 - r, 3.7);
}

// Yu & Standish (1991); thesis Appendix D, c(r_ij, n0), corrected:
//   c(r, rho0) = 10.288 * 10^(-1.4566 rho0)
//                * (-1.0002 + 0.1126 r + 5.8455 r^2 - 7.9488 r^3 + 3.1222 r^4)
// for r <= 0.741, else 0. The thesis prints 10^(C1 n0) C2 with C1 = 10.288
// and C2 = -1.4566, i.e. the prefactor and the exponent swapped, and the
// porosity n0 where the packing density rho0 = 1 - n0 belongs. The
// polynomial is ~1e-4 at r = 0.741, so c is continuous there.
double lmpm_mixing_function_c(double r, double initial_packing_density) {
  if (r > kLmpmInteractionCutoffRatio) return 0.0;
  const double size_polynomial = -1.0002 + r * (0.1126 + r * (5.8455 + r * (-7.9488 + r * 3.1222)));
  return 10.288 * std::pow(10.0, -1.4566 * initial_packing_density) * size_polynomial;
}

// Yu & Standish (1991); thesis Appendix D, d(r_ij, n0), corrected:
//   d(r, rho0) = (-1.3092 + 15.039 rho0 - 37.453 rho0^2 + 40.869 rho0^3
//                 - 17.110 rho0^4)
//                * (-1.0029 + 0.3589 r + 10.970 r^2 - 22.197 r^3 + 12.434 r^4)
// for r <= 0.741, else 0. The thesis prints +22.197 r^3 (then the polynomial
// is 18 at the cut-off instead of ~0.004) and n0 in place of rho0.
double lmpm_mixing_function_d(double r, double initial_packing_density) {
  if (r > kLmpmInteractionCutoffRatio) return 0.0;
  const double rho = initial_packing_density;
  const double density_polynomial =
      -1.3092 + rho * (15.039 + rho * (-37.453 + rho * (40.869 + rho * -17.110)));
  const double size_polynomial = -1.0029 + r * (0.3589 + r * (10.970 + r * (-22.197 + r * 12.434)));
  return density_polynomial * size_polynomial;
}

// Yu & Standish (1991): V = max_i V_i, phi = 1 / V. Thesis Sec. 2.5.2,
// e = max(e_i^*).
LmpmResult lmpm_packing_fraction(const std::vector<double>& diameters,
                                 const std::vector<double>& volume_fractions,
                                 const std::vector<double>& initial_porosities,
                                 const LmpmOptions& options) {
  validate(diameters, volume_fractions, initial_porosities, options);
  const std::vector<ModelClass> classes =
      model_classes(diameters, volume_fractions, initial_porosities);

  LmpmResult result;
  result.partial_specific_volumes.assign(diameters.size(), std::nullopt);
  std::size_t controlling = 0;
  IndexRange controlling_range{0, 0};
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const Candidate candidate = candidate_for_class(classes, i, options);
    result.partial_specific_volumes[classes[i].input_index] = candidate.specific_volume;
    // Strictly greater: on a tie the coarsest class is reported.
    if (i == 0 || candidate.specific_volume > result.specific_volume) {
      result.specific_volume = candidate.specific_volume;
      controlling = i;
      controlling_range = candidate.mixture;
    }
  }
  result.packing_fraction = 1.0 / result.specific_volume;
  result.porosity = 1.0 - result.packing_fraction;
  result.controlling_class = classes[controlling].input_index;
  for (std::size_t j = controlling_range.first; j <= controlling_range.last; ++j)
    result.controlling_mixture.push_back(classes[j].input_index);
  return result;
}

LmpmResult lmpm_packing_fraction(const std::vector<double>& diameters,
                                 const std::vector<double>& volume_fractions,
                                 double initial_porosity, const LmpmOptions& options) {
  return lmpm_packing_fraction(diameters, volume_fractions,
                               std::vector<double>(diameters.size(), initial_porosity), options);
}

// Solid volume of a component per unit total mass is w_i / rho_i.
std::vector<double> volume_fractions_from_mass_fractions(const std::vector<double>& mass_fractions,
                                                         const std::vector<double>& densities) {
  require(mass_fractions.size() == densities.size(),
          "LMPM: " + std::to_string(mass_fractions.size()) + " mass fractions but " +
              std::to_string(densities.size()) + " densities");
  std::vector<double> volumes(mass_fractions.size());
  double total = 0.0;
  for (std::size_t i = 0; i < mass_fractions.size(); ++i) {
    require(std::isfinite(mass_fractions[i]) && mass_fractions[i] >= 0.0,
            "LMPM: mass fraction of class " + std::to_string(i) + " must be >= 0");
    require(std::isfinite(densities[i]) && densities[i] > 0.0,
            "LMPM: density of class " + std::to_string(i) + " must be > 0");
    volumes[i] = mass_fractions[i] / densities[i];
    total += volumes[i];
  }
  require(total > 0.0, "LMPM: all mass fractions are zero");
  for (double& v : volumes) v /= total;
  return volumes;
}

}  // namespace ppipe::physics
