// find_contacts against hand-built configurations and an O(N^2) search over
// every periodic image.
#include "stages/geometry/contact_finder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "stages/physics/random_stream.h"

namespace ppipe::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool lexicographically_positive(const ImageIndex& n) {
  if (n[0] != 0) return n[0] > 0;
  if (n[1] != 0) return n[1] > 0;
  return n[2] > 0;
}

// Every (i <= j, image) pair within (d_i + d_j)/2 + gap, by checking all
// images up to `max_image` cell translations in every direction.
ContactLists brute_force(const PeriodicCell& cell, const std::vector<Vec3>& positions,
                         const std::vector<double>& diameters, double gap, int max_image) {
  ContactLists lists;
  const std::size_t n = positions.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 ri = cell.wrap(positions[i]);
    for (std::size_t j = i; j < n; ++j) {
      const Vec3 rj = cell.wrap(positions[j]);
      for (int a = -max_image; a <= max_image; ++a)
        for (int b = -max_image; b <= max_image; ++b)
          for (int c = -max_image; c <= max_image; ++c) {
            const ImageIndex image = {a, b, c};
            if (i == j && !lexicographically_positive(image)) continue;
            const Vec3 dr = subtract(add(rj, cell.image_shift(image)), ri);
            const double distance = norm(dr);
            const double contact = 0.5 * (diameters[i] + diameters[j]);
            Contact found;
            found.i = static_cast<std::uint32_t>(i);
            found.j = static_cast<std::uint32_t>(j);
            found.image = image;
            found.centre_distance = distance;
            found.overlap = contact - distance;
            if (distance < contact) {
              lists.contacts.push_back(found);
            } else if (distance - contact < gap) {
              lists.near_pairs.push_back(found);
            }
          }
    }
  }
  auto order = [](const Contact& p, const Contact& q) {
    return std::tie(p.i, p.j, p.image) < std::tie(q.i, q.j, q.image);
  };
  std::sort(lists.contacts.begin(), lists.contacts.end(), order);
  std::sort(lists.near_pairs.begin(), lists.near_pairs.end(), order);
  return lists;
}

void expect_same_pairs(const std::vector<Contact>& got, const std::vector<Contact>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].i, want[k].i) << k;
    EXPECT_EQ(got[k].j, want[k].j) << k;
    EXPECT_EQ(got[k].image, want[k].image) << k;
    EXPECT_NEAR(got[k].centre_distance, want[k].centre_distance, 1e-9) << k;
    EXPECT_NEAR(got[k].overlap, want[k].overlap, 1e-9) << k;
  }
}

// Separation vector of a found pair, from its image index.
Vec3 separation_of(const PeriodicCell& cell, const std::vector<Vec3>& positions,
                   const Contact& contact) {
  return subtract(add(cell.wrap(positions[contact.j]), cell.image_shift(contact.image)),
                  cell.wrap(positions[contact.i]));
}

TEST(FindContacts, HandBuiltAcrossBoundariesOfANegativelyTiltedCell) {
  CellShape shape;
  shape.lx = shape.ly = shape.lz = 10.0;
  shape.xy = -3.0;
  shape.xz = 2.0;
  shape.yz = -1.5;
  const PeriodicCell cell({-2.0, 1.0, 0.0}, shape);
  const Vec3 a = cell.a(), b = cell.b(), c = cell.c();
  const Vec3 A = cell.to_cartesian({0.02, 0.03, 0.04});
  // B's image B - a sits at A + (-1.5, 0, 0): distance 1.5 < (2 + 1.4)/2
  // = 1.7, overlap 0.2.
  const Vec3 v_ab = {-1.5, 0.0, 0.0};
  const Vec3 B = add(add(A, v_ab), a);
  // C's image C - b sits at A + (0.3, -1.2, 0.4): |.| = sqrt(1.69) = 1.3
  // < (2 + 0.8)/2 = 1.4, overlap 0.1 (crossing y shifts x by xy = -3).
  const Vec3 v_ac = {0.3, -1.2, 0.4};
  const Vec3 C = add(add(A, v_ac), b);
  // D's image D - c sits at A + (0.5, 0.6, -1.0): |.| = sqrt(1.61) =
  // 1.268858 > (2 + 0.5)/2 = 1.25: no contact, surface gap 0.018858.
  const Vec3 v_ad = {0.5, 0.6, -1.0};
  const Vec3 D = add(add(A, v_ad), c);
  // E = A + (0, 9.6, 0): ignoring the tilt, E would sit 0.4 below A and
  // overlap it; its true nearest image E - b = A + (3, -0.4, 0) is 3.03 away.
  const Vec3 E = add(A, {0.0, 9.6, 0.0});
  const std::vector<Vec3> positions = {A, B, C, D, E};
  const std::vector<double> diameters = {2.0, 1.4, 0.8, 0.5, 1.0};
  // Every other pair is at least 2.2 apart (by hand: B-C 2.2, B-D 2.32,
  // C-D 2.29, C-E 2.84, D-E 2.87, B-E 4.52), far beyond contact + gap.

  ContactSearchOptions options;
  options.gap_limit = 0.05;
  const ContactLists lists = find_contacts(cell, positions, diameters, options);

  ASSERT_EQ(lists.contacts.size(), 2u);
  EXPECT_EQ(lists.contacts[0].i, 0u);
  EXPECT_EQ(lists.contacts[0].j, 1u);
  EXPECT_NEAR(lists.contacts[0].centre_distance, 1.5, 1e-12);
  EXPECT_NEAR(lists.contacts[0].overlap, 0.2, 1e-12);
  const Vec3 s01 = separation_of(cell, positions, lists.contacts[0]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s01[k], v_ab[k], 1e-12);

  EXPECT_EQ(lists.contacts[1].i, 0u);
  EXPECT_EQ(lists.contacts[1].j, 2u);
  EXPECT_NEAR(lists.contacts[1].centre_distance, 1.3, 1e-12);
  EXPECT_NEAR(lists.contacts[1].overlap, 0.1, 1e-12);
  const Vec3 s02 = separation_of(cell, positions, lists.contacts[1]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s02[k], v_ac[k], 1e-12);

  ASSERT_EQ(lists.near_pairs.size(), 1u);
  EXPECT_EQ(lists.near_pairs[0].i, 0u);
  EXPECT_EQ(lists.near_pairs[0].j, 3u);
  EXPECT_NEAR(lists.near_pairs[0].centre_distance, std::sqrt(1.61), 1e-12);
  EXPECT_NEAR(-lists.near_pairs[0].overlap, std::sqrt(1.61) - 1.25, 1e-12);
  const Vec3 s03 = separation_of(cell, positions, lists.near_pairs[0]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s03[k], v_ad[k], 1e-12);

  // Without a gap limit, no near pairs; a per-pair limit can exclude D.
  EXPECT_TRUE(find_contacts(cell, positions, diameters).near_pairs.empty());
  options.pair_gap_limit = [](std::size_t, std::size_t j) { return j == 3 ? 0.01 : 0.05; };
  EXPECT_TRUE(find_contacts(cell, positions, diameters, options).near_pairs.empty());
}

TEST(FindContacts, MatchesBruteForceForPolydisperseSpheresInATiltedCell) {
  // 300 spheres, log-uniform diameters in [1, 20], random centres at a
  // nominal packing fraction of 0.35 (many overlaps), cell with negative
  // tilts.
  physics::RandomStream stream(2024);
  const std::size_t n = 300;
  std::vector<double> diameters(n);
  double solid_volume = 0.0;
  for (double& d : diameters) {
    d = std::exp(std::log(20.0) * stream.uniform01());
    solid_volume += kPi / 6.0 * d * d * d;
  }
  const double edge = std::cbrt(solid_volume / 0.35);
  CellShape shape;
  shape.lx = edge;
  shape.ly = 0.9 * edge;
  shape.lz = 1.1 * edge;
  shape.xy = -0.3 * edge;
  shape.xz = 0.2 * edge;
  shape.yz = -0.45 * 0.9 * edge;
  const PeriodicCell cell({-5.0, 3.0, 1.0}, shape);
  std::vector<Vec3> positions(n);
  for (Vec3& r : positions) {
    // Some centres outside the cell, to exercise wrapping.
    r = cell.to_cartesian(
        {3 * stream.uniform01() - 1, 3 * stream.uniform01() - 1, 3 * stream.uniform01() - 1});
  }
  ContactSearchOptions options;
  options.gap_limit = 0.3;
  const ContactLists got = find_contacts(cell, positions, diameters, options);
  const ContactLists want = brute_force(cell, positions, diameters, 0.3, 2);
  EXPECT_GT(want.contacts.size(), 100u);  // the comparison is not vacuous
  EXPECT_GT(want.near_pairs.size(), 10u);
  expect_same_pairs(got.contacts, want.contacts);
  expect_same_pairs(got.near_pairs, want.near_pairs);
}

TEST(FindContacts, SphereOverlapsTwoImagesAndItselfInATinyCube) {
  // Unit cube; a sphere of diameter 1.6 at the corner, one of 0.2 at
  // (0.5, 0, 0).
  //  - small vs big: images of the small one at x = +0.5 and x = -0.5 are
  //    0.5 < 0.9 from the big centre: 2 contacts (images (0,0,0), (-1,0,0));
  //    (0.5, +-1, 0) is sqrt(1.25) = 1.118 > 0.9 away.
  //  - big vs its own images: distance 1 (3 directions, counted once each)
  //    and sqrt(2) (6 face diagonals) are < 1.6; sqrt(3) and 2 are not.
  //    9 self contacts, overlaps 0.6 and 1.6 - sqrt(2).
  const PeriodicCell cell = PeriodicCell::cube(1.0);
  const std::vector<Vec3> positions = {{0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}};
  const std::vector<double> diameters = {1.6, 0.2};
  const ContactLists lists = find_contacts(cell, positions, diameters);
  ASSERT_EQ(lists.contacts.size(), 11u);
  int self_axis = 0, self_diagonal = 0, pair = 0;
  for (const Contact& contact : lists.contacts) {
    if (contact.i == 0 && contact.j == 0) {
      if (std::abs(contact.centre_distance - 1.0) < 1e-12) {
        ++self_axis;
        EXPECT_NEAR(contact.overlap, 0.6, 1e-12);
      } else {
        ++self_diagonal;
        EXPECT_NEAR(contact.centre_distance, std::sqrt(2.0), 1e-12);
      }
    } else {
      ASSERT_EQ(contact.i, 0u);
      ASSERT_EQ(contact.j, 1u);
      ++pair;
      EXPECT_NEAR(contact.centre_distance, 0.5, 1e-12);
    }
  }
  EXPECT_EQ(self_axis, 3);
  EXPECT_EQ(self_diagonal, 6);
  EXPECT_EQ(pair, 2);
}

TEST(FindContacts, MatchesBruteForceWhenReachExceedsTheCell) {
  // Spheres up to 2.5 wide in a tilted cell 2-3 wide: several images of
  // the same pair, and self contacts, are in range.
  physics::RandomStream stream(99);
  CellShape shape;
  shape.lx = 3.0;
  shape.ly = 2.5;
  shape.lz = 2.0;
  shape.xy = -1.2;
  shape.xz = 0.9;
  shape.yz = -1.0;
  const PeriodicCell cell({0.5, -0.5, 0.0}, shape);
  std::vector<Vec3> positions;
  std::vector<double> diameters;
  for (int k = 0; k < 12; ++k) {
    positions.push_back(
        cell.to_cartesian({stream.uniform01(), stream.uniform01(), stream.uniform01()}));
    diameters.push_back(0.1 + 2.4 * stream.uniform01());
  }
  ContactSearchOptions options;
  options.gap_limit = 0.2;
  const ContactLists got = find_contacts(cell, positions, diameters, options);
  const ContactLists want = brute_force(cell, positions, diameters, 0.2, 5);
  EXPECT_GT(want.contacts.size(), 40u);
  expect_same_pairs(got.contacts, want.contacts);
  expect_same_pairs(got.near_pairs, want.near_pairs);
}

// The reach of a sphere's grid search must include the gap limit:
// r_i + R_class + gap. With it shortened to r_i + R_class, a near pair whose
// partner lies in the next grid cell, or across the periodic boundary, is
// never visited. The three tests below guard against that mutation.

TEST(FindContacts, NearPairAcrossThePeriodicBoundaryByHand) {
  // Cube of edge 10, diameters 0.9, centres at x = 8.85 and x = 0.05: the
  // image of the second at x = 10.05 is 1.2 away, a surface gap of
  // 1.2 - 0.9 = 0.3 < 0.5. One grid cell per axis (two spheres in a
  // volume of 1000), so the first sphere's reach 0.45 + 0.45 + 0.5 = 1.4
  // must take it past x = 10, into image (1, 0, 0).
  const PeriodicCell cell = PeriodicCell::cube(10.0);
  const std::vector<Vec3> positions = {{8.85, 5.0, 5.0}, {0.05, 5.0, 5.0}};
  const std::vector<double> diameters = {0.9, 0.9};
  ContactSearchOptions options;
  options.gap_limit = 0.5;
  const ContactLists lists = find_contacts(cell, positions, diameters, options);
  EXPECT_TRUE(lists.contacts.empty());
  ASSERT_EQ(lists.near_pairs.size(), 1u);
  EXPECT_EQ(lists.near_pairs[0].i, 0u);
  EXPECT_EQ(lists.near_pairs[0].j, 1u);
  EXPECT_EQ(lists.near_pairs[0].image, (ImageIndex{1, 0, 0}));
  EXPECT_NEAR(lists.near_pairs[0].centre_distance, 1.2, 1e-12);
  EXPECT_NEAR(lists.near_pairs[0].overlap, -0.3, 1e-12);
  // A gap limit of 0.3 or less drops it (the gap must be strictly below).
  options.gap_limit = 0.29;
  EXPECT_TRUE(find_contacts(cell, positions, diameters, options).near_pairs.empty());
}

// `pairs` pairs of unit spheres, each pair separated along the normal of a
// cell face (so that the separation in that fractional coordinate is the
// full centre distance over the face width) by 1 + g, g uniform in
// (0.05, 0.95) * gap: every pair is a near pair, and wherever a grid-cell
// boundary or the periodic boundary falls between the two, the first one
// (lower index, the one that keeps the pair) has to reach past
// 1 = r_i + R_class to find it. Half the pairs start within 1.5 of a face,
// so many straddle the periodic boundary.
void near_pairs_along_face_normals(const PeriodicCell& cell, int pairs, double gap,
                                   std::uint64_t seed, std::vector<Vec3>& positions,
                                   std::vector<double>& diameters) {
  physics::RandomStream stream(seed);
  const Vec3 normals[3] = {cross(cell.b(), cell.c()), cross(cell.c(), cell.a()),
                           cross(cell.a(), cell.b())};
  const Vec3 widths = cell.perpendicular_widths();
  for (int p = 0; p < pairs; ++p) {
    const int axis = p % 3;
    Vec3 s = {stream.uniform01(), stream.uniform01(), stream.uniform01()};
    if (p % 2 == 1) s[axis] = 1.0 - 1.5 * stream.uniform01() / widths[axis];
    const Vec3 first = cell.to_cartesian(s);
    const double distance = 1.0 + gap * (0.05 + 0.9 * stream.uniform01());
    const double scale = distance / norm(normals[axis]);
    const Vec3 step = {scale * normals[axis][0], scale * normals[axis][1],
                       scale * normals[axis][2]};
    positions.push_back(first);
    positions.push_back(add(first, step));
    diameters.push_back(1.0);
    diameters.push_back(1.0);
  }
}

TEST(FindContacts, NearPairsAcrossGridCellsAndThePeriodicBoundaryInACube) {
  const PeriodicCell cell = PeriodicCell::cube(12.0);
  std::vector<Vec3> positions;
  std::vector<double> diameters;
  near_pairs_along_face_normals(cell, 300, 0.4, 31, positions, diameters);
  ContactSearchOptions options;
  options.gap_limit = 0.4;
  const ContactLists got = find_contacts(cell, positions, diameters, options);
  const ContactLists want = brute_force(cell, positions, diameters, 0.4, 1);
  EXPECT_GE(want.near_pairs.size(), 300u);  // every built pair, and a few chance ones
  expect_same_pairs(got.contacts, want.contacts);
  expect_same_pairs(got.near_pairs, want.near_pairs);
  int across_boundary = 0;
  for (const Contact& pair : want.near_pairs) {
    if (pair.image != ImageIndex{0, 0, 0}) ++across_boundary;
  }
  EXPECT_GT(across_boundary, 50);
}

TEST(FindContacts, NearPairsAcrossGridCellsAndThePeriodicBoundaryInTiltedCells) {
  // Positive and negative tilts; the second cell has tilts beyond LAMMPS's
  // limits, so its face widths are far below its edge lengths.
  CellShape moderate;
  moderate.lx = 12.0;
  moderate.ly = 11.0;
  moderate.lz = 13.0;
  moderate.xy = 3.5;
  moderate.xz = -4.0;
  moderate.yz = 2.5;
  CellShape strong;
  strong.lx = 10.0;
  strong.ly = 12.0;
  strong.lz = 11.0;
  strong.xy = -8.0;
  strong.xz = 7.0;
  strong.yz = -9.0;
  std::uint64_t seed = 5;
  for (const PeriodicCell& cell :
       {PeriodicCell({1.0, -2.0, 0.5}, moderate), PeriodicCell({-3.0, 0.0, 4.0}, strong)}) {
    std::vector<Vec3> positions;
    std::vector<double> diameters;
    near_pairs_along_face_normals(cell, 240, 0.5, seed++, positions, diameters);
    ContactSearchOptions options;
    options.gap_limit = 0.5;
    const ContactLists got = find_contacts(cell, positions, diameters, options);
    const ContactLists want = brute_force(cell, positions, diameters, 0.5, 2);
    EXPECT_GE(want.near_pairs.size(), 240u);
    expect_same_pairs(got.contacts, want.contacts);
    expect_same_pairs(got.near_pairs, want.near_pairs);
  }
}

TEST(FindContacts, RejectsBadInput) {
  const PeriodicCell cell = PeriodicCell::cube(10.0);
  EXPECT_THROW(find_contacts(cell, {{0, 0, 0}}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(find_contacts(cell, {{0, 0, 0}}, {0.0}), std::invalid_argument);
  ContactSearchOptions options;
  options.gap_limit = 0.1;
  options.pair_gap_limit = [](std::size_t, std::size_t) { return 0.5; };
  EXPECT_THROW(find_contacts(cell, {{0, 0, 0}, {1.05, 0, 0}}, {1.0, 1.0}, options),
               std::invalid_argument);
}

}  // namespace
}  // namespace ppipe::geometry
