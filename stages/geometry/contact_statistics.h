// Coordination numbers, rattlers and overlaps from a contact list
// (thesis Sec. 2.1.2 and Appendix A, with the corrections in
// docs/geometry.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "stages/geometry/contact_finder.h"

namespace ppipe::geometry {

// Contacts per sphere. Each contact adds one to both of its spheres; a
// sphere touching its own image (i == j) gains two, one for each side.
std::vector<int> contact_counts(const std::vector<Contact>& contacts, std::size_t sphere_count);

// Eq. 2.3, corrected: Z = 2M/N, the mean number of contacts per sphere
// (the thesis prints M/N; the isostatic Z = 6 it quotes is 2M/N).
// Zero for no spheres.
double mean_coordination_number(const std::vector<int>& counts);

// Eq. 2.4: Z_nr = M_{Z>=k} / N_{Z>=k}, where N_{Z>=k} is the number of
// spheres with at least k contacts and M_{Z>=k} is the sum of those spheres'
// contact counts (a contact between two such spheres counts twice, once per
// sphere, exactly as in Z = 2M/N; a contact with a rattler counts once).
// Single pass: rattlers are not removed before counting. k = 4 for
// frictionless spheres (thesis Sec. 2.1.2). Zero if no sphere qualifies.
double nonrattler_coordination_number(const std::vector<int>& counts, int min_contacts = 4);

// The variant common in the jamming literature: rattlers are removed, the
// contacts of the remaining spheres recounted, and this repeated until every
// remaining sphere has at least k contacts among the remaining ones. Returns
// the mean contact number of the remaining spheres (0 if none remain);
// `remaining` receives their count if not null.
double nonrattler_coordination_number_pruned(const std::vector<Contact>& contacts,
                                             std::size_t sphere_count, int min_contacts = 4,
                                             std::size_t* remaining = nullptr);

// The network left by that pruning, and its isostatic excess: its contacts
// minus 3 (N_nr - 1) + 1, the fewest contacts with which N_nr frictionless
// spheres in a periodic cell can form a rigid (jammed) network in 3D
// (Goodrich, Liu & Nagel, PRL 109, 095704 (2012): N_c^min = d (N - 1) + 1).
// A negative excess means the network cannot be rigid however Z_nr looks
// (docs/analysis.md); 0 when no sphere remains.
struct PrunedNetwork {
  std::size_t spheres = 0;
  std::size_t contacts = 0;
  double mean_coordination = 0.0;
  std::int64_t isostatic_excess = 0;
};
PrunedNetwork rattler_pruned_network(const std::vector<Contact>& contacts,
                                     std::size_t sphere_count, int min_contacts = 4);

// Fraction of spheres with fewer than k contacts (rattlers, Sec. 2.1.2).
double rattler_fraction(const std::vector<int>& counts, int min_contacts = 4);

// Fraction of spheres with no contact.
double zero_contact_fraction(const std::vector<int>& counts);

// Relative overlap of a contact (Appendix A.1): overlap / radius of the
// smaller sphere, delta / min(r_i, r_j). This is the largest of the two
// per-sphere ratios delta / r_i that Figs. A.3-A.4 plot; dividing by the
// smaller diameter would give half of it.
double relative_overlap(const Contact& contact, const std::vector<double>& diameters);

struct RelativeOverlapSummary {
  double max = 0.0;
  double percentile_99 = 0.0;  // linear interpolation between order statistics
  std::size_t contact_count = 0;
};

// Max and 99th percentile of relative_overlap over the contacts (zeros for
// an empty list). The percentile interpolates linearly between the sorted
// values at rank p (n - 1), the common default of statistics packages.
RelativeOverlapSummary summarize_relative_overlaps(const std::vector<Contact>& contacts,
                                                   const std::vector<double>& diameters);

}  // namespace ppipe::geometry
