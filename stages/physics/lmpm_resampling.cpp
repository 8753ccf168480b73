#include "stages/physics/lmpm_resampling.h"

#include <algorithm>
#include <stdexcept>

#include "stages/physics/lmpm_common_porosity.h"
#include "stages/physics/lmpm_sample_classes.h"

namespace ppipe::physics {

ResampledPackingFractions resample_packing_fractions(const SamplingRequest& request,
                                                     const ResamplingSettings& settings,
                                                     RandomStream& stream) {
  if (settings.resamplings == 0) throw std::invalid_argument("resampling: R must be >= 1");
  if (settings.bins == 0) throw std::invalid_argument("resampling: needs at least one bin");
  ResampledPackingFractions result;
  result.lmpm_components.reserve(settings.resamplings);
  result.lmpm_bins.reserve(settings.resamplings);
  const std::size_t component_count = request.components.size();
  for (std::size_t r = 0; r < settings.resamplings; ++r) {
    const ParticleSample sample = sample_particles(request, stream);
    const SizeClasses components = size_classes_from_components(
        sample.diameters_um, sample.components, component_count, settings.class_diameter);
    result.lmpm_components.push_back(
        CommonPorosityLmpm(components.diameters, components.volume_fractions, settings.options)
            .packing_fraction(settings.initial_porosity));
    const SizeClasses bins = size_classes_from_bins(
        sample.diameters_um, std::min(settings.bins, sample.diameters_um.size()),
        settings.bin_rule, settings.bin_diameter);
    result.lmpm_bins.push_back(
        CommonPorosityLmpm(bins.diameters, bins.volume_fractions, settings.options)
            .packing_fraction(settings.initial_porosity));
    if (settings.master_curve) {
      result.master_curve.push_back(settings.master_curve->packing_fraction(sample.diameters_um));
    }
  }
  return result;
}

}  // namespace ppipe::physics
