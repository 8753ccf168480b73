// The spread of model packing fractions over fresh samples of N particles
// from a blend's size distributions (thesis Sec. 4.2, Fig. 4.13: "The LMPM
// and MC standard deviations were based on 1000 particle resamplings").
// The LMPM and the master curve are deterministic, but the sample they
// read is not: its component means, volume fractions and size bins vary
// from draw to draw, and so do their predictions.
#pragma once

#include <cstddef>
#include <vector>

#include "stages/physics/lmpm.h"
#include "stages/physics/master_curve_lookup.h"
#include "stages/physics/particle_sampling.h"
#include "stages/physics/random_stream.h"

namespace ppipe::physics {

struct ResamplingSettings {
  std::size_t resamplings = 1000;                        // R
  double initial_porosity = kLmpmThesisInitialPorosity;  // n0 of every class
  std::size_t bins = 200;  // at most this many size bins for the binned LMPM (capped at N)
  BinRule bin_rule = BinRule::EqualVolume;
  BinDiameter bin_diameter = BinDiameter::VolumeWeightedMean;
  BinDiameter class_diameter = BinDiameter::ArithmeticMean;  // of the component classes
  LmpmOptions options;
  // When set, the master curve's prediction is resampled too.
  const MasterCurveLookup* master_curve = nullptr;
};

// R packing fractions of each predictor, one per fresh sample.
struct ResampledPackingFractions {
  std::vector<double> lmpm_components;  // classes: the sample's component means
  std::vector<double> lmpm_bins;        // classes: the size bins of the sample
  std::vector<double> master_curve;     // empty without a master curve
};

// Draws `settings.resamplings` samples with `request` (its target_count is
// N) from `stream`. Throws std::invalid_argument as sample_particles() and
// the models do.
ResampledPackingFractions resample_packing_fractions(const SamplingRequest& request,
                                                     const ResamplingSettings& settings,
                                                     RandomStream& stream);

}  // namespace ppipe::physics
