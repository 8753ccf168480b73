// Size classes of a particle sample for the LMPM: the sample's diameters cut
// into bins, each bin one class with one diameter and its share of the solid
// volume. Thesis Sec. 5.3 proposes classes between diameters D_1 ... D_k; the
// rule that cuts them decides whether the LMPM converges as the bins get
// finer (docs/packing-models.md, "Bins of the sample").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ppipe::physics {

// How the diameter of a size bin is taken from the diameters of its members.
enum class BinDiameter {
  // The arithmetic (number) mean, D[1,0]. The default: the thesis represents
  // each component by its mean diameter (Sec. 4.2).
  ArithmeticMean,
  // The volume-weighted (De Brouckere) mean D[4,3] = sum d^4 / sum d^3, the
  // mean seen by the solid volume the bin contributes.
  VolumeWeightedMean,
};

// Where the bin edges lie.
enum class BinRule {
  // Equal widths in ln d between the smallest and the largest diameter, the
  // classes "between diameters D_1 ... D_k" of Sec. 5.3; empty bins are
  // left out. A bin never mixes sizes more than exp(ln(d_max/d_min)/k)
  // apart, so the LMPM's answer converges with k. The default.
  LogDiameter,
  // Equal particle counts, as the thesis bins particles for its master curve
  // (Sec. 2.5.1). One bin can straddle two components of very different size
  // when the coarse one has few particles, so the LMPM does not converge
  // with k on the thesis blends (docs/packing-models.md).
  EqualCount,
  // Consecutive sorted particles until each bin holds 1/k of the solid
  // volume (the last bin may hold less); a coarse component with few
  // particles still gets its share of the bins.
  EqualVolume,
};

struct SizeClasses {
  std::vector<double> diameters;         // one per class: per bin increasing, or per component
                                         // in recipe order
  std::vector<double> volume_fractions;  // bin solid volume / total, sum 1
  std::vector<std::size_t> particle_counts;
};

// The recipe's names of the rules ("log_diameter", "equal_count",
// "equal_volume"); throws std::invalid_argument on another name.
BinRule bin_rule_from_name(const std::string& name);
const char* bin_rule_name(BinRule rule);

// LMPM classes from a particle sample by `rule`, at most bin_count of them
// (fewer when bins are empty: LogDiameter, or EqualVolume with a few large
// particles). Requires 1 <= bin_count <= number of particles and diameters
// > 0; throws std::invalid_argument otherwise.
SizeClasses size_classes_from_bins(const std::vector<double>& particle_diameters,
                                   std::size_t bin_count, BinRule rule,
                                   BinDiameter bin_diameter = BinDiameter::ArithmeticMean);

// The EqualCount rule: bin b holds sorted particles floor(b N / k) ..
// floor((b + 1) N / k) - 1, so counts differ by at most one.
SizeClasses size_classes_from_equal_count_bins(
    const std::vector<double>& particle_diameters, std::size_t bin_count,
    BinDiameter bin_diameter = BinDiameter::ArithmeticMean);

}  // namespace ppipe::physics
