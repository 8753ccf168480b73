#include "stages/lammps/contact_classes.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "stages/physics/coordination.h"

namespace ppipe::lammps {

ParticleClasses particle_classes(const std::vector<double>& diameters,
                                 const std::vector<int>& types, int component_count) {
  if (types.size() != diameters.size()) {
    throw std::invalid_argument("particle_classes: one type per particle needed");
  }
  ParticleClasses c;
  c.components = component_count;
  if (!diameters.empty()) {
    c.large = physics::size_classes(
        diameters, physics::size_split_diameter(diameters, kSmallParticlePercentile));
  }
  c.component.reserve(types.size());
  for (int t : types) {
    if (t < 1 || t > component_count) {
      throw std::invalid_argument("particle_classes: atom type " + std::to_string(t) +
                                  " outside 1.." + std::to_string(component_count));
    }
    c.component.push_back(t - 1);
  }
  return c;
}

ContactClassCounts count_contact_classes(const ParticleClasses& classes,
                                         const PackingAnalysis& analysis) {
  const std::size_t n = classes.component.size();
  if (analysis.contact_counts.size() != n) {
    throw std::invalid_argument("count_contact_classes: the analysis is of another packing");
  }
  ContactClassCounts counts;
  std::array<double, 3> by_large{};  // 0, 1 or 2 large particles in the pair
  for (const auto& contact : analysis.lists.contacts) {
    by_large[classes.large.at(contact.i) + classes.large.at(contact.j)] += 1.0;
  }
  counts.small_small = by_large[0];
  counts.small_large = by_large[1];
  counts.large_large = by_large[2];
  counts.contact_numbers.assign(static_cast<std::size_t>(classes.components) * kContactNumberBins, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int bin = std::min(analysis.contact_counts[i], kContactNumberBins - 1);
    ++counts.contact_numbers[static_cast<std::size_t>(classes.component[i]) * kContactNumberBins +
                             static_cast<std::size_t>(bin)];
  }
  return counts;
}

}  // namespace ppipe::lammps
