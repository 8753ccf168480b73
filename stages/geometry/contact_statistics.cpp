#include "stages/geometry/contact_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppipe::geometry {

namespace {

void check_ids(const Contact& contact, std::size_t sphere_count) {
  if (contact.i >= sphere_count || contact.j >= sphere_count) {
    throw std::out_of_range("contact refers to a sphere beyond the sphere count");
  }
}

}  // namespace

std::vector<int> contact_counts(const std::vector<Contact>& contacts, std::size_t sphere_count) {
  std::vector<int> counts(sphere_count, 0);
  for (const Contact& contact : contacts) {
    check_ids(contact, sphere_count);
    ++counts[contact.i];
    ++counts[contact.j];  // i == j: the second side of a self-image contact
  }
  return counts;
}

double mean_coordination_number(const std::vector<int>& counts) {
  // Eq. 2.3 corrected: sum of counts = 2M, so the mean is 2M/N.
  if (counts.empty()) return 0.0;
  double total = 0.0;
  for (int z : counts) total += z;
  return total / static_cast<double>(counts.size());
}

double nonrattler_coordination_number(const std::vector<int>& counts, int min_contacts) {
  // Eq. 2.4: M_{Z>=k} / N_{Z>=k}.
  double contacts_of_nonrattlers = 0.0;
  std::size_t nonrattlers = 0;
  for (int z : counts) {
    if (z >= min_contacts) {
      contacts_of_nonrattlers += z;
      ++nonrattlers;
    }
  }
  return nonrattlers == 0 ? 0.0 : contacts_of_nonrattlers / static_cast<double>(nonrattlers);
}

double nonrattler_coordination_number_pruned(const std::vector<Contact>& contacts,
                                             std::size_t sphere_count, int min_contacts,
                                             std::size_t* remaining) {
  const PrunedNetwork network = rattler_pruned_network(contacts, sphere_count, min_contacts);
  if (remaining != nullptr) *remaining = network.spheres;
  return network.mean_coordination;
}

PrunedNetwork rattler_pruned_network(const std::vector<Contact>& contacts,
                                     std::size_t sphere_count, int min_contacts) {
  std::vector<int> counts = contact_counts(contacts, sphere_count);
  std::vector<char> removed(sphere_count, 0);
  // Removing a rattler lowers its partners' counts, which may make them
  // rattlers in turn; repeat until nothing changes.
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t s = 0; s < sphere_count; ++s) {
      if (!removed[s] && counts[s] < min_contacts) {
        removed[s] = 1;
        changed = true;
      }
    }
    if (!changed) break;
    std::fill(counts.begin(), counts.end(), 0);
    for (const Contact& contact : contacts) {
      if (removed[contact.i] || removed[contact.j]) continue;
      ++counts[contact.i];
      ++counts[contact.j];
    }
  }
  std::size_t ends = 0;  // contact ends on kept spheres: two per kept contact
  std::size_t kept = 0;
  for (std::size_t s = 0; s < sphere_count; ++s) {
    if (removed[s]) continue;
    ends += static_cast<std::size_t>(counts[s]);
    ++kept;
  }
  PrunedNetwork network;
  network.spheres = kept;
  network.contacts = ends / 2;
  if (kept > 0) {
    network.mean_coordination = static_cast<double>(ends) / static_cast<double>(kept);
    network.isostatic_excess = static_cast<std::int64_t>(network.contacts) -
                               (3 * (static_cast<std::int64_t>(kept) - 1) + 1);
  }
  return network;
}

double rattler_fraction(const std::vector<int>& counts, int min_contacts) {
  if (counts.empty()) return 0.0;
  const auto rattlers =
      std::count_if(counts.begin(), counts.end(), [&](int z) { return z < min_contacts; });
  return static_cast<double>(rattlers) / static_cast<double>(counts.size());
}

double zero_contact_fraction(const std::vector<int>& counts) {
  if (counts.empty()) return 0.0;
  const auto isolated = std::count(counts.begin(), counts.end(), 0);
  return static_cast<double>(isolated) / static_cast<double>(counts.size());
}

double relative_overlap(const Contact& contact, const std::vector<double>& diameters) {
  check_ids(contact, diameters.size());
  const double smaller_radius = 0.5 * std::min(diameters[contact.i], diameters[contact.j]);
  return contact.overlap / smaller_radius;
}

RelativeOverlapSummary summarize_relative_overlaps(const std::vector<Contact>& contacts,
                                                   const std::vector<double>& diameters) {
  RelativeOverlapSummary summary;
  summary.contact_count = contacts.size();
  if (contacts.empty()) return summary;
  std::vector<double> values;
  values.reserve(contacts.size());
  for (const Contact& contact : contacts) values.push_back(relative_overlap(contact, diameters));
  std::sort(values.begin(), values.end());
  summary.max = values.back();
  const double rank = 0.99 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double weight = rank - static_cast<double>(below);
  summary.percentile_99 = values[below] + weight * (values[above] - values[below]);
  return summary;
}

}  // namespace ppipe::geometry
