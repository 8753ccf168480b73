// LMPM size classes from the components of a particle sample: each
// component is one class, its diameter the component's mean diameter in the
// sample and its volume fraction the component's share of the sample's
// solid volume. The thesis represents a blend this way (Sec. 4.2:
// "Component diameters are set to the average component diameters"), and
// so its LMPM prediction varies from sample to sample with the component
// means and solid volume fractions. The refinement of Sec. 5.3, k size
// bins of the sample itself, is size_classes_from_bins() in
// physics/size_bins.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "stages/physics/lmpm.h"

namespace ppipe::physics {

// One class per component index 0..component_count-1, in that order; a
// component without particles gets diameter 1 (any value: it takes no
// part) and fraction 0. The diameter is the arithmetic mean D[1,0] or the
// volume-weighted mean D[4,3] of the component's particles. Throws
// std::invalid_argument if the sizes differ, a component index is out of
// range or a diameter is not finite and positive.
SizeClasses size_classes_from_components(const std::vector<double>& particle_diameters,
                                         const std::vector<std::int32_t>& components,
                                         std::size_t component_count,
                                         BinDiameter class_diameter = BinDiameter::ArithmeticMean);

}  // namespace ppipe::physics
