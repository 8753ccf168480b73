// No pair is missed by ppipe/jkr on a packing of size ratio 10, under the
// stages' `neighbor multi` (collection intervals from the place stage's
// chooser) and under `bin`: per sphere, the partners the style holds in its
// contact memory (touching and bonded beyond contact) equal a brute-force
// count over all pairs and periodic images, and so do the project's own
// counts (packing_monitor.h, from positions and diameters).
//
// Bonded pairs need a history: the spheres first sit at random, overlapping
// (every overlapping pair forms a contact), then every diameter shrinks by
// `shrink`, which opens each pair's gap by exactly that much. A pair then
// touches if its overlap exceeded `shrink`, and stays bonded if its overlap
// was within delta_c below it. As `shrink` exceeds every delta_c, no pair
// that was apart comes within its tear-off distance, so the project's
// assumption (a near pair was once a contact) holds and the counts must agree.
#include <gtest/gtest.h>
#include <lammps/library.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "stages/lammps/adhesive_contact_fix.h"
#include "stages/lammps/lammps_data_file.h"
#include "stages/lammps/lammps_input.h"
#include "stages/lammps/lammps_session.h"
#include "stages/lammps/packing_monitor.h"
#include "stages/physics/collection_intervals.h"
#include "stages/physics/random_stream.h"
#include "tests/lammps/neighbor_style_param.h"
#include "tests/support/temp_dir.h"

namespace ppipe::lammps {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGamma = 0.03;
constexpr double kEffectiveModulus = 2.5;  // E = 5, nu = 0

// Critical overlap delta_c = a0^2 / (2 6^(1/3) R*) with a0 = (9 pi gamma
// R*^2 / E*)^(1/3) (thesis Sec. 2.2.1.2), written out here so that the
// expected counts do not come from the code under test.
double tear_off_overlap(double r_i, double r_j) {
  const double r_star = r_i * r_j / (r_i + r_j);
  const double a0 = std::cbrt(9.0 * kPi * kGamma * r_star * r_star / kEffectiveModulus);
  return a0 * a0 / (2.0 * std::cbrt(6.0) * r_star);
}

// 800 spheres, diameters log-uniform in [1, 10] (both ends present), at
// random in a cell with tilts of either sign, at a nominal phi of 0.45:
// every size pairs with every other, some across the periodic boundaries.
DataFileState random_polydisperse_packing() {
  physics::RandomStream stream(77);
  DataFileState s;
  double solid = 0.0;
  for (int i = 0; i < 800; ++i) {
    const double d = i == 0 ? 1.0 : i == 1 ? 10.0 : std::pow(10.0, stream.uniform01());
    s.diameters.push_back(d);
    s.types.push_back(d < 3.0 ? 1 : 2);
    solid += kPi / 6.0 * d * d * d;
  }
  const double edge = std::cbrt(solid / 0.45);
  s.box_h = {edge, 0.21 * edge, -0.13 * edge, 0, edge, 0.17 * edge, 0, 0, edge};
  s.box_origin = {-1.0, 0.5, 2.0};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double u = stream.uniform01(), v = stream.uniform01(), w = stream.uniform01();
    const auto& h = s.box_h;
    s.positions.push_back({s.box_origin[0] + h[0] * u + h[1] * v + h[2] * w,
                           s.box_origin[1] + h[4] * v + h[5] * w, s.box_origin[2] + h[8] * w});
  }
  s.atom_types = 2;
  return s;
}

// Overlap r_i + r_j - |r_j - r_i + H n| of every pair and periodic image n
// within `reach` of touching, by brute force. H is upper triangular
// (row-major box_h); separations are first reduced to fractional
// coordinates in [-1/2, 1/2], after which images n in {-1, 0, 1}^3 contain
// every one within a reach below the cell's widths.
struct PairOverlap {
  std::size_t i, j;
  double overlap;
};
std::vector<PairOverlap> brute_force_pairs(const std::vector<std::array<double, 3>>& x,
                                           const std::vector<double>& radii,
                                           const std::array<double, 9>& h, double reach) {
  std::vector<PairOverlap> pairs;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      // Back substitution for s = H^-1 d, then s -= round(s).
      double sz = dz / h[8];
      double sy = (dy - h[5] * sz) / h[4];
      double sx = (dx - h[1] * sy - h[2] * sz) / h[0];
      sx -= std::round(sx);
      sy -= std::round(sy);
      sz -= std::round(sz);
      const double radsum = radii[i] + radii[j];
      for (int a = -1; a <= 1; ++a) {
        for (int b = -1; b <= 1; ++b) {
          for (int c = -1; c <= 1; ++c) {
            const double fx = sx + a, fy = sy + b, fz = sz + c;
            const double rx = h[0] * fx + h[1] * fy + h[2] * fz;
            const double ry = h[4] * fy + h[5] * fz;
            const double rz = h[8] * fz;
            const double overlap = radsum - std::sqrt(rx * rx + ry * ry + rz * rz);
            if (overlap > -reach) pairs.push_back({i, j, overlap});
          }
        }
      }
    }
  }
  return pairs;
}

class JkrContactCount : public ::testing::TestWithParam<NeighborStyle> {};

TEST_P(JkrContactCount, NoPairMissedAtSizeRatioTen) {
  testing::TempDir dir;
  const DataFileState packing = random_polydisperse_packing();
  write_lammps_data_file(dir / "packing.data", packing, "jkr contact count test");
  const std::size_t n = packing.size();

  DriverControl control;
  control.start_data = dir / "packing.data";
  control.atom_types = 2;
  control.contact.model = ContactModel::Jkr;
  control.contact.surface_energy = kGamma;
  control.neighbor.style = GetParam();
  control.neighbor.collection_upper_diameters =
      physics::choose_collection_intervals(packing.diameters, packing.box_h[0]).upper_diameters;
  control.check_interval = 1;
  RecordProperty("collections", static_cast<int>(control.neighbor.collection_upper_diameters.size()));
  ASSERT_GE(control.neighbor.collection_upper_diameters.size(), 2u);  // a multi-level list

  LammpsSession lammps;
  lammps.commands(fresh_setup_commands(control));
  lammps.commands(model_commands(control));
  lammps.command("run 0 post no");  // every overlapping pair forms a contact

  // All diameters shrink by more than the largest delta_c, of the two
  // largest spheres (0.18 here, below the skin of 0.5).
  const double shrink = tear_off_overlap(5.0, 5.0);
  auto* radius = static_cast<double*>(lammps_extract_atom(lammps.handle(), "radius"));
  ASSERT_NE(radius, nullptr);
  std::vector<double> before(n), after(n);
  std::vector<std::array<double, 3>> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int local = lammps.local_index(static_cast<int>(i) + 1);
    before[i] = radius[local];
    after[i] = before[i] - 0.5 * shrink;
    radius[local] = after[i];
  }
  lammps.command("run 0 post no");
  for (std::size_t i = 0; i < n; ++i) x[i] = lammps.position(static_cast<int>(i) + 1);

  // Expected, per sphere: overlapping before (a contact formed), and now
  // either overlapping or within the pair's tear-off distance.
  std::vector<int> expected(n, 0);
  int touching = 0, bonded = 0;
  for (const PairOverlap& p : brute_force_pairs(x, before, packing.box_h, 0.0)) {
    const double now = p.overlap - shrink;
    if (now <= -tear_off_overlap(after[p.i], after[p.j])) continue;
    ++expected[p.i];
    ++expected[p.j];
    ++(now > 0.0 ? touching : bonded);
  }
  RecordProperty("touching_pairs", touching);
  RecordProperty("bonded_pairs", bonded);
  EXPECT_GT(touching, 500);
  EXPECT_GT(bonded, 50);  // a test with something held in tension

  auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lammps.handle());
  const int fix_index = lmp->modify->find_fix(AdhesiveContactFix::kFixId);
  ASSERT_GE(fix_index, 0);
  const auto* memory = dynamic_cast<AdhesiveContactFix*>(lmp->modify->fix[fix_index]);
  ASSERT_NE(memory, nullptr);

  const geometry::PeriodicCell cell(
      {packing.box_origin[0], packing.box_origin[1], packing.box_origin[2]},
      {packing.box_h[0], packing.box_h[4], packing.box_h[8], packing.box_h[1], packing.box_h[2],
       packing.box_h[5]});
  GatheredAtoms atoms;
  atoms.positions = x;
  for (double r : after) atoms.diameters.push_back(2.0 * r);
  atoms.velocities.assign(n, {0, 0, 0});
  atoms.images.assign(n, {0, 0, 0});
  const PackingAnalysis mine = analyse_packing(cell, atoms, control.contact);
  std::vector<int> project = mine.contact_counts;
  for (const geometry::Contact& c : mine.lists.near_pairs) {
    ++project[c.i];
    ++project[c.j];
  }

  int style_differs = 0, project_differs = 0;
  double worst_force_error = 0.0, largest_force = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const int id = static_cast<int>(i) + 1;
    if (memory->partner_count(lammps.local_index(id)) != expected[i]) ++style_differs;
    if (project[i] != expected[i]) ++project_differs;
    const auto f = lammps.force(id);
    for (int k = 0; k < 3; ++k) {
      worst_force_error = std::max(worst_force_error, std::abs(f[k] - mine.net_force[i][k]));
      largest_force = std::max(largest_force, std::abs(f[k]));
    }
  }
  EXPECT_EQ(style_differs, 0);
  EXPECT_EQ(project_differs, 0);
  EXPECT_EQ(mine.lists.contacts.size(), static_cast<std::size_t>(touching));
  EXPECT_EQ(mine.lists.near_pairs.size(), static_cast<std::size_t>(bonded));
  // At rest the style's forces are the JKR forces of these pairs.
  EXPECT_LT(worst_force_error, 1e-9 * largest_force);
}

INSTANTIATE_TEST_SUITE_P(NeighborStyles, JkrContactCount, both_neighbor_styles(),
                         neighbor_style_test_name);

}  // namespace
}  // namespace ppipe::lammps
