// Coordination numbers, rattlers and overlaps on hand-built contact lists.
#include "stages/geometry/contact_statistics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ppipe::geometry {
namespace {

Contact make_contact(std::uint32_t i, std::uint32_t j, double overlap = 0.01) {
  Contact contact;
  contact.i = i;
  contact.j = j;
  contact.overlap = overlap;
  return contact;
}

// Spheres 0 and 1 touch each other and 2, 3, 4; sphere 5 touches nothing.
// Counts: 0 -> 4, 1 -> 4, 2, 3, 4 -> 2 each, 5 -> 0; M = 7 contacts.
std::vector<Contact> two_hubs() {
  return {make_contact(0, 1), make_contact(0, 2), make_contact(0, 3), make_contact(0, 4),
          make_contact(1, 2), make_contact(1, 3), make_contact(1, 4)};
}

TEST(ContactStatistics, CountsAndCoordinationByHand) {
  const std::vector<int> counts = contact_counts(two_hubs(), 6);
  EXPECT_EQ(counts, (std::vector<int>{4, 4, 2, 2, 2, 0}));
  // Z = 2M/N = 14/6 (Eq. 2.3 as corrected; M/N would give 7/6).
  EXPECT_DOUBLE_EQ(mean_coordination_number(counts), 14.0 / 6.0);
  // Z_nr = (4 + 4) / 2: spheres 0 and 1 have >= 4 contacts.
  EXPECT_DOUBLE_EQ(nonrattler_coordination_number(counts), 4.0);
  EXPECT_DOUBLE_EQ(rattler_fraction(counts), 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(zero_contact_fraction(counts), 1.0 / 6.0);
}

TEST(ContactStatistics, PrunedNonRattlersByHand) {
  // Removing the rattlers 2..5 leaves 0 and 1 with one contact each, so
  // they go too: nothing remains.
  std::size_t remaining = 99;
  EXPECT_DOUBLE_EQ(nonrattler_coordination_number_pruned(two_hubs(), 6, 4, &remaining), 0.0);
  EXPECT_EQ(remaining, 0u);

  // A complete graph on 0..4 (each sphere 4 contacts) plus sphere 5 hanging
  // on 0. Single pass: (5 + 4*4) / 5 = 4.2. Pruned: 5 goes, K5 stays, 4.0.
  std::vector<Contact> k5;
  for (std::uint32_t i = 0; i < 5; ++i)
    for (std::uint32_t j = i + 1; j < 5; ++j) k5.push_back(make_contact(i, j));
  k5.push_back(make_contact(0, 5));
  EXPECT_DOUBLE_EQ(nonrattler_coordination_number(contact_counts(k5, 6)), 4.2);
  EXPECT_DOUBLE_EQ(nonrattler_coordination_number_pruned(k5, 6, 4, &remaining), 4.0);
  EXPECT_EQ(remaining, 5u);
}

// K5 plus a pendant sphere: the pruned network is K5, 10 contacts on 5
// spheres; isostatic needs 3 (5 - 1) + 1 = 13, so the excess is -3 (K5 is
// not rigid in 3D). K8 (28 contacts, 8 spheres, isostatic 22): +6.
TEST(ContactStatistics, IsostaticExcessOfThePrunedNetworkByHand) {
  auto complete = [](std::uint32_t n) {
    std::vector<Contact> c;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) c.push_back(make_contact(i, j));
    return c;
  };
  std::vector<Contact> k5 = complete(5);
  k5.push_back(make_contact(0, 5));
  const PrunedNetwork small = rattler_pruned_network(k5, 6, 4);
  EXPECT_EQ(small.spheres, 5u);
  EXPECT_EQ(small.contacts, 10u);
  EXPECT_DOUBLE_EQ(small.mean_coordination, 4.0);
  EXPECT_EQ(small.isostatic_excess, -3);
  const PrunedNetwork k8 = rattler_pruned_network(complete(8), 8, 4);
  EXPECT_EQ(k8.contacts, 28u);
  EXPECT_EQ(k8.isostatic_excess, 6);
  // Nothing left: no excess to speak of.
  EXPECT_EQ(rattler_pruned_network(two_hubs(), 6, 4).isostatic_excess, 0);
}

TEST(ContactStatistics, SelfImageContactCountsTwice) {
  const std::vector<int> counts = contact_counts({make_contact(1, 1)}, 2);
  EXPECT_EQ(counts, (std::vector<int>{0, 2}));
}

TEST(ContactStatistics, RelativeOverlapUsesTheSmallerRadius) {
  // d = 2 and d = 1 overlapping by 0.05: 0.05 / 0.5 = 0.1.
  EXPECT_DOUBLE_EQ(relative_overlap(make_contact(0, 1, 0.05), {2.0, 1.0}), 0.1);
  EXPECT_THROW(relative_overlap(make_contact(0, 2, 0.05), {2.0, 1.0}), std::out_of_range);
}

TEST(ContactStatistics, OverlapSummaryByHand) {
  // 100 contacts between spheres of radius 1 with overlaps 0.01 k,
  // k = 1..100, listed out of order. Max 1.0; the 99th percentile sits at
  // rank 0.99 * 99 = 98.01 between 0.99 and 1.00: 0.99 + 0.01 * 0.01.
  std::vector<Contact> contacts;
  for (int k = 100; k >= 1; --k) contacts.push_back(make_contact(0, 1, 0.01 * k));
  const RelativeOverlapSummary summary = summarize_relative_overlaps(contacts, {2.0, 2.0});
  EXPECT_EQ(summary.contact_count, 100u);
  EXPECT_DOUBLE_EQ(summary.max, 1.0);
  EXPECT_NEAR(summary.percentile_99, 0.9901, 1e-12);
  const RelativeOverlapSummary empty = summarize_relative_overlaps({}, {});
  EXPECT_EQ(empty.max, 0.0);
}

}  // namespace
}  // namespace ppipe::geometry
