// What the driver counts of the contact network at every check beyond the
// scalar time series, for the figures that follow a run's contacts
// (thesis Sec. 4.1): the contacts between small and large particles
// (Fig. 4.4: small are the particles within the 95th percentile of
// diameter, large those above it) and each component's particles by
// contact number (Figs. 4.5 and 4.7b). Only overlapping contacts count, as
// in Z; JKR pairs bonded beyond contact do not.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "stages/lammps/packing_monitor.h"

namespace ppipe::lammps {

// Contact numbers 0 .. kContactNumberBins - 2 have a bin each; the last bin
// holds every particle with kContactNumberBins - 1 contacts or more (a large
// particle among fines can touch hundreds; the figures show the first few).
inline constexpr int kContactNumberBins = 32;

// The thesis's split of Fig. 4.4 (the coordination stage's default
// split_percentile, so that the last check agrees with its
// size_class_contacts table).
inline constexpr double kSmallParticlePercentile = 95.0;

// Which class and component each particle belongs to; fixed for a run (the
// diameters and types do not change).
struct ParticleClasses {
  std::vector<int> large;      // 1 if d > the 95th percentile of d, else 0
  std::vector<int> component;  // LAMMPS atom type - 1 (recipe order)
  int components = 0;
};

// types: LAMMPS atom types 1 .. component_count, in atom order.
ParticleClasses particle_classes(const std::vector<double>& diameters,
                                 const std::vector<int>& types, int component_count);

struct ContactClassCounts {
  double small_small = 0.0;
  double small_large = 0.0;
  double large_large = 0.0;
  // components x kContactNumberBins, row-major: particles of component c
  // with z contacts (the last bin: z >= kContactNumberBins - 1).
  std::vector<std::int32_t> contact_numbers;
};

ContactClassCounts count_contact_classes(const ParticleClasses& classes,
                                         const PackingAnalysis& analysis);

}  // namespace ppipe::lammps
