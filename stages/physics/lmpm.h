// The linear mixing packing model (LMPM) of Yu & Standish (1991), with the
// controlling-mixture rule of Frings et al. (2008): the packing fraction of a
// random packing of spheres in K size classes, from the class diameters, the
// solid volume fractions and the initial (monosized) porosity of each class.
// Thesis Sec. 2.5.2 and Appendix D; docs/packing-models.md lists every
// equation, its source and where this code departs from the printed thesis.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "stages/physics/size_bins.h"

namespace ppipe::physics {

// Yu & Standish (1991). The throat between three touching spheres of
// diameter D passes a sphere of diameter up to (2/sqrt(3) - 1) D = 0.1547 D.
inline constexpr double kLmpmCriticalEntranceRatio = 0.154;
// Yu & Standish (1991): above this size ratio two classes mix ideally, so the
// mixing functions c and d are zero.
inline constexpr double kLmpmInteractionCutoffRatio = 0.741;
// Thesis Sec. 4.2: the common initial porosity that fits the simulations.
inline constexpr double kLmpmThesisInitialPorosity = 0.361;

// Which specific volume enters the filling and occupation terms of a class
// outside the controlling mixture.
enum class UnmixedVolume {
  // Its own monosized specific volume 1/(1 - n0_j), as in the thesis's
  // printed formula (after Frings et al. 2008) and in the binary linear
  // packing model that Yu & Standish (1991) generalise. The default.
  OwnClass,
  // The controlling mixture's specific volume V_mix, as the thesis authors'
  // published scripts compute it. Only for reproducing the thesis numbers;
  // it differs from OwnClass only when the controlling mixture has
  // interacting classes and there are classes outside it.
  ControllingMixture,
};

struct LmpmOptions {
  double critical_entrance_ratio = kLmpmCriticalEntranceRatio;
  UnmixedVolume unmixed_volume = UnmixedVolume::OwnClass;
};

struct LmpmResult {
  double packing_fraction = 0.0;  // phi = 1 / specific_volume
  double porosity = 0.0;          // 1 - phi
  double specific_volume = 0.0;   // V = max_i V_i, bulk volume per solid volume
  // Input index of the class i whose candidate V_i is the maximum (on a tie,
  // the coarsest such class).
  std::size_t controlling_class = 0;
  // Input indices of the classes in that candidate's controlling mixture
  // n..m, coarsest first.
  std::vector<std::size_t> controlling_mixture;
  // The candidate V_i ("partial specific volume", thesis Sec. 2.5.2) of every
  // input class, in input order; empty for a class of zero volume fraction,
  // which takes no part in the model.
  std::vector<std::optional<double>> partial_specific_volumes;
};

// The LMPM packing fraction. diameters: any one length unit, > 0 (only their
// ratios matter). volume_fractions: solid volume fractions >= 0 that sum to 1
// within 1e-6 (they are rescaled to sum to exactly 1). initial_porosities:
// one per class, each in (0, 1). Classes may come in any order; classes of
// zero fraction are skipped. Throws std::invalid_argument on bad input.
LmpmResult lmpm_packing_fraction(const std::vector<double>& diameters,
                                 const std::vector<double>& volume_fractions,
                                 const std::vector<double>& initial_porosities,
                                 const LmpmOptions& options = {});

// The same with one initial porosity shared by every class.
LmpmResult lmpm_packing_fraction(const std::vector<double>& diameters,
                                 const std::vector<double>& volume_fractions,
                                 double initial_porosity, const LmpmOptions& options = {});

// --- The interaction functions (thesis Appendix D, corrected) -------------
// r is a size ratio d_small / d_large in [0, 1].

// Filling function a(r): the fraction of a small class's monosized volume
// that disappears into the voids of a coarse skeleton. a(0) = 1, a(1) = 0.
double lmpm_filling_function(double r);
// Occupation function b(r): the fraction of a large class's void volume that
// is taken over by the fine skeleton it is embedded in. b(0) = 1, b(1) = 0.
double lmpm_occupation_function(double r);
// Mixing functions c(r, rho0) and d(r, rho0) of two classes inside a
// controlling mixture whose initial packing density (1 - porosity) is rho0.
// Both are zero for r > 0.741.
double lmpm_mixing_function_c(double r, double initial_packing_density);
double lmpm_mixing_function_d(double r, double initial_packing_density);

// --- Inputs ---------------------------------------------------------------

// Solid volume fractions X_i = (w_i / rho_i) / sum_j (w_j / rho_j) from mass
// fractions w_i >= 0 (not all zero) and particle densities rho_i > 0 (any
// one unit). The mass fractions need not be normalised. Throws
// std::invalid_argument on bad input.
std::vector<double> volume_fractions_from_mass_fractions(const std::vector<double>& mass_fractions,
                                                         const std::vector<double>& densities);

// Size classes of a particle sample (the bins and their rules) are in
// stages/physics/size_bins.h.

}  // namespace ppipe::physics
