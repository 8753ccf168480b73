// What the LAMMPS stages report about a packing at every check, computed by
// the project from the gathered particle state alone (positions, diameters,
// velocities, the cell): the contact list and its forces, the coordination
// numbers, the packing fraction, the Cundall parameter and the pressure.
// Nothing here reads LAMMPS's neighbour lists or contact counts (the Debian
// LAMMPS can miss pairs with triclinic boxes and `neighbor multi`).
//
// A contact is a pair whose spheres overlap. With the JKR model, pairs that
// do not overlap but sit within their tear-off distance delta_c are "bonded
// beyond contact": listed and counted separately, their (tensile) force
// included in the force sums, but not in Z. Which of them pull is decided
// by the pair style's contact memory (GatheredAtoms::adhesive_memory): a
// pair that approached to within delta_c without touching exerts no force in
// ppipe/jkr, and none here. Without a memory (a state not gathered from a
// running ppipe/jkr) every such pair counts as bonded, as if it had touched.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "stages/geometry/contact_finder.h"
#include "stages/geometry/periodic_cell.h"
#include "stages/lammps/contact_force_model.h"

namespace ppipe::lammps {

// A pair of atoms by their indices in GatheredAtoms, first < second.
using AtomPair = std::pair<std::uint32_t, std::uint32_t>;

struct GatheredAtoms {
  std::vector<geometry::Vec3> positions;   // as the simulation holds them
  std::vector<std::array<int, 3>> images;  // LAMMPS image flags
  std::vector<geometry::Vec3> velocities;
  std::vector<double> diameters;
  // The pairs ppipe/jkr holds in adhesive contact (its contact memory,
  // AdhesiveContactFix), sorted; absent when no adhesive style runs. A JKR
  // pair apart by less than delta_c pulls only if it touched before
  // (hysteresis, Fig. 2.1): the memory, not the gap, says which.
  std::optional<std::vector<AtomPair>> adhesive_memory;
  std::size_t size() const { return diameters.size(); }
};

struct PackingAnalysis {
  geometry::ContactLists lists;           // contacts and bonded-beyond-contact pairs
  std::vector<double> contact_force;      // per lists.contacts: normal force, > 0 repulsive
  std::vector<double> bonded_force;       // per lists.near_pairs
  std::vector<int> contact_counts;        // overlapping contacts per particle
  std::vector<geometry::Vec3> net_force;  // per particle, sum of its pair forces
  double volume = 0.0;
  double packing_fraction = 0.0;         // sum of sphere volumes / V
  double mean_coordination = 0.0;        // Z = 2M/N (Eq. 2.3, corrected)
  double nonrattler_coordination = 0.0;  // Z_nr, Eq. 2.4 (single pass)
  double nonrattler_coordination_pruned = 0.0;
  // Contacts of the rattler-pruned network minus the isostatic minimum
  // 3 (N_nr - 1) + 1 (geometry::rattler_pruned_network): negative means the
  // network cannot be rigid, whatever its Z_nr.
  std::int64_t isostatic_excess = 0;
  double rattler_fraction = 0.0;  // fewer than min_contacts contacts
  double zero_contact_fraction = 0.0;
  double max_relative_overlap = 0.0;  // delta / min(r_i, r_j)
  double relative_overlap_p99 = 0.0;
  double cundall = 0.0;         // Eq. 3.2, +inf without contact forces
  double kinetic_energy = 0.0;  // translational, sum 1/2 m v^2
  double max_speed = 0.0;
  // Eq. 2.19 from the contact list: (2 KE + sum_c F_c r_c) / (3 V).
  double virial_pressure = 0.0;
  // Every position and velocity finite, every diameter finite and > 0;
  // if not, nothing else is computed.
  bool finite = true;
};

// Unit mass density (the thesis authors' scripts: `set type * density 1`).
PackingAnalysis analyse_packing(const geometry::PeriodicCell& cell, const GatheredAtoms& atoms,
                                const ContactSettings& contact, int min_contacts = 4);

}  // namespace ppipe::lammps
