#include "stages/lammps/packing_monitor.h"

#include <algorithm>
#include <cmath>

#include "stages/geometry/contact_statistics.h"
#include "stages/physics/contact_mechanics.h"
#include "stages/physics/equilibrium_criteria.h"

namespace ppipe::lammps {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool all_finite(const GatheredAtoms& atoms) {
  auto finite3 = [](const geometry::Vec3& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
  };
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    if (!finite3(atoms.positions[i]) || !finite3(atoms.velocities[i]) ||
        !(std::isfinite(atoms.diameters[i]) && atoms.diameters[i] > 0.0)) {
      return false;
    }
  }
  return true;
}

// Forces of one list, their contribution to the net particle forces, to the
// summed pair-force magnitudes (both sides) and to the virial sum F r.
struct ForceSums {
  std::vector<geometry::Vec3> net;
  double magnitudes_both_sides = 0.0;
  double virial = 0.0;
};

std::vector<double> pair_forces(const geometry::PeriodicCell& cell, const GatheredAtoms& atoms,
                                const std::vector<double>& masses,
                                const std::vector<geometry::Vec3>& wrapped,
                                const std::vector<geometry::Contact>& pairs,
                                const ContactForceModel& model, ForceSums& sums) {
  std::vector<double> forces;
  forces.reserve(pairs.size());
  for (const geometry::Contact& c : pairs) {
    // Separation from i to j's image: wrap(r_j) + H n - wrap(r_i).
    const geometry::Vec3 sep =
        geometry::subtract(geometry::add(wrapped[c.j], cell.image_shift(c.image)), wrapped[c.i]);
    const double distance = geometry::norm(sep);
    const geometry::Vec3 unit_ji = {-sep[0] / distance, -sep[1] / distance, -sep[2] / distance};
    const geometry::Vec3 dv = geometry::subtract(atoms.velocities[c.i], atoms.velocities[c.j]);
    const double separating_speed = geometry::dot(dv, unit_ji);
    const double force = model.normal_force(0.5 * atoms.diameters[c.i], 0.5 * atoms.diameters[c.j],
                                            masses[c.i], masses[c.j], c.overlap, separating_speed);
    forces.push_back(force);
    sums.magnitudes_both_sides += 2.0 * std::abs(force);
    sums.virial += force * distance;
    if (c.i != c.j) {  // a sphere and its own image: the two sides cancel
      for (int k = 0; k < 3; ++k) {
        sums.net[c.i][k] += force * unit_ji[k];
        sums.net[c.j][k] -= force * unit_ji[k];
      }
    }
  }
  return forces;
}

}  // namespace

PackingAnalysis analyse_packing(const geometry::PeriodicCell& cell, const GatheredAtoms& atoms,
                                const ContactSettings& contact, int min_contacts) {
  PackingAnalysis a;
  const std::size_t n = atoms.size();
  a.volume = cell.volume();
  a.finite = all_finite(atoms);
  if (!a.finite) return a;

  const ContactForceModel model(contact);
  std::vector<double> masses(n);
  double solid_volume = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = atoms.diameters[i];
    solid_volume += kPi / 6.0 * d * d * d;
    masses[i] = physics::sphere_mass(d, 1.0);
    const auto& v = atoms.velocities[i];
    const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    a.kinetic_energy += 0.5 * masses[i] * v2;
    a.max_speed = std::max(a.max_speed, std::sqrt(v2));
  }
  a.packing_fraction = solid_volume / a.volume;

  geometry::ContactSearchOptions options;
  if (contact.model == ContactModel::Jkr && contact.surface_energy > 0.0) {
    const double largest = *std::max_element(atoms.diameters.begin(), atoms.diameters.end());
    options.gap_limit = model.bonded_reach(0.5 * largest, 0.5 * largest);
    options.pair_gap_limit = [&](std::size_t i, std::size_t j) {
      return std::min(options.gap_limit,
                      model.bonded_reach(0.5 * atoms.diameters[i], 0.5 * atoms.diameters[j]));
    };
  }
  a.lists = geometry::find_contacts(cell, atoms.positions, atoms.diameters, options);
  if (atoms.adhesive_memory) {
    // Within reach is not enough: only the pairs ppipe/jkr holds pull.
    const std::vector<AtomPair>& memory = *atoms.adhesive_memory;
    std::erase_if(a.lists.near_pairs, [&](const geometry::Contact& c) {
      return !std::binary_search(memory.begin(), memory.end(), AtomPair{c.i, c.j});
    });
  }

  std::vector<geometry::Vec3> wrapped(n);
  for (std::size_t i = 0; i < n; ++i) wrapped[i] = cell.wrap(atoms.positions[i]);
  ForceSums sums;
  sums.net.assign(n, {0.0, 0.0, 0.0});
  a.contact_force = pair_forces(cell, atoms, masses, wrapped, a.lists.contacts, model, sums);
  a.bonded_force = pair_forces(cell, atoms, masses, wrapped, a.lists.near_pairs, model, sums);
  double net_sum = 0.0;
  for (const auto& f : sums.net) net_sum += geometry::norm(f);
  a.net_force = std::move(sums.net);
  a.cundall = physics::cundall_parameter(net_sum, sums.magnitudes_both_sides);
  a.virial_pressure = (2.0 * a.kinetic_energy + sums.virial) / (3.0 * a.volume);

  a.contact_counts = geometry::contact_counts(a.lists.contacts, n);
  a.mean_coordination = geometry::mean_coordination_number(a.contact_counts);
  a.nonrattler_coordination =
      geometry::nonrattler_coordination_number(a.contact_counts, min_contacts);
  const geometry::PrunedNetwork pruned =
      geometry::rattler_pruned_network(a.lists.contacts, n, min_contacts);
  a.nonrattler_coordination_pruned = pruned.mean_coordination;
  a.isostatic_excess = pruned.isostatic_excess;
  a.rattler_fraction = geometry::rattler_fraction(a.contact_counts, min_contacts);
  a.zero_contact_fraction = geometry::zero_contact_fraction(a.contact_counts);
  const auto overlaps = geometry::summarize_relative_overlaps(a.lists.contacts, atoms.diameters);
  a.max_relative_overlap = overlaps.max;
  a.relative_overlap_p99 = overlaps.percentile_99;
  return a;
}

}  // namespace ppipe::lammps
