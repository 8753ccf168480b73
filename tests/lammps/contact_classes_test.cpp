// The per-check contact classes of stages/lammps/contact_classes.h, on
// packings counted by hand.
#include "stages/lammps/contact_classes.h"

#include <gtest/gtest.h>

#include <numeric>

namespace ppipe::lammps {
namespace {

PackingAnalysis with_contacts(std::size_t n, const std::vector<std::pair<int, int>>& pairs) {
  PackingAnalysis a;
  a.contact_counts.assign(n, 0);
  for (const auto& [i, j] : pairs) {
    geometry::Contact c;
    c.i = static_cast<std::uint32_t>(i);
    c.j = static_cast<std::uint32_t>(j);
    c.overlap = 0.01;
    a.lists.contacts.push_back(c);
    ++a.contact_counts[i];
    ++a.contact_counts[j];
  }
  return a;
}

// Four particles, d = 1, 1, 1, 10: the 95th percentile lies between the
// third and the fourth order statistic (1 + 0.85 * 9 = 8.65), so only the
// d = 10 particle is large. Contacts 0-1, 1-2 (S-S), 0-3, 2-3 (S-L).
TEST(ContactClasses, SmallAndLargeSplitAtThe95thPercentile) {
  const ParticleClasses classes = particle_classes({1, 1, 1, 10}, {1, 1, 2, 2}, 2);
  EXPECT_EQ(classes.large, (std::vector<int>{0, 0, 0, 1}));
  EXPECT_EQ(classes.component, (std::vector<int>{0, 0, 1, 1}));
  const ContactClassCounts counts =
      count_contact_classes(classes, with_contacts(4, {{0, 1}, {1, 2}, {0, 3}, {2, 3}}));
  EXPECT_EQ(counts.small_small, 2.0);
  EXPECT_EQ(counts.small_large, 2.0);
  EXPECT_EQ(counts.large_large, 0.0);
  // Every particle has two contacts: component 0 holds particles 0 and 1,
  // component 1 particles 2 and 3.
  ASSERT_EQ(counts.contact_numbers.size(), 2u * kContactNumberBins);
  EXPECT_EQ(counts.contact_numbers[0 * kContactNumberBins + 2], 2);
  EXPECT_EQ(counts.contact_numbers[1 * kContactNumberBins + 2], 2);
  EXPECT_EQ(std::accumulate(counts.contact_numbers.begin(), counts.contact_numbers.end(), 0), 4);
}

// A large particle touching 40 small ones, and one small particle without
// contact: 40 S-L contacts; the large one lands in the open last bin (z >=
// 31), the small ones in z = 1 and z = 0.
TEST(ContactClasses, ManyContactsGoToTheOpenLastBin) {
  std::vector<double> diameters(42, 1.0);
  diameters[0] = 10.0;
  std::vector<std::pair<int, int>> pairs;
  for (int j = 1; j <= 40; ++j) pairs.emplace_back(0, j);
  const ParticleClasses classes = particle_classes(diameters, std::vector<int>(42, 1), 1);
  const ContactClassCounts counts = count_contact_classes(classes, with_contacts(42, pairs));
  EXPECT_EQ(counts.small_large, 40.0);
  EXPECT_EQ(counts.small_small + counts.large_large, 0.0);
  EXPECT_EQ(counts.contact_numbers[kContactNumberBins - 1], 1);
  EXPECT_EQ(counts.contact_numbers[1], 40);
  EXPECT_EQ(counts.contact_numbers[0], 1);
}

TEST(ContactClasses, RejectsTypesOutsideTheComponents) {
  EXPECT_THROW(particle_classes({1, 1}, {1, 3}, 2), std::invalid_argument);
  EXPECT_THROW(particle_classes({1, 1}, {1}, 2), std::invalid_argument);
  const ParticleClasses classes = particle_classes({1, 1}, {1, 1}, 1);
  EXPECT_THROW(count_contact_classes(classes, with_contacts(3, {})), std::invalid_argument);
}

}  // namespace
}  // namespace ppipe::lammps
