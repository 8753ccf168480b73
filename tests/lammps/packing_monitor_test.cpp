// The project's own analysis of a packing (packing_monitor.h) on scenes
// small enough to work out by hand: forces of the contact models, the
// Cundall parameter, the virial pressure, counts across periodic images
// and JKR pairs bonded beyond contact.
#include "stages/lammps/packing_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stages/physics/contact_mechanics.h"

namespace ppipe::lammps {
namespace {

constexpr double kPi = 3.14159265358979323846;

GatheredAtoms atoms_at(const std::vector<geometry::Vec3>& positions,
                       const std::vector<double>& diameters) {
  GatheredAtoms a;
  a.positions = positions;
  a.diameters = diameters;
  a.velocities.assign(positions.size(), {0, 0, 0});
  a.images.assign(positions.size(), {0, 0, 0});
  return a;
}

ContactSettings hertz() { return ContactSettings{}; }  // E = 5, nu = 0, e = 0.1

TEST(PackingMonitor, TwoSpheresAtRest) {
  const auto cell = geometry::PeriodicCell::cube(10.0);
  const auto atoms = atoms_at({{2, 2, 2}, {2.99, 2, 2}}, {1, 1});
  const PackingAnalysis a = analyse_packing(cell, atoms, hertz());
  // delta = 0.01: F = 4/3 * 2.5 * sqrt(1/4) * 0.01^1.5 = 1/600.
  ASSERT_EQ(a.lists.contacts.size(), 1u);
  EXPECT_NEAR(a.contact_force[0], 1.0 / 600.0, 1e-15);
  EXPECT_NEAR(a.max_relative_overlap, 0.02, 1e-12);  // delta / r_min
  EXPECT_EQ(a.contact_counts, (std::vector<int>{1, 1}));
  EXPECT_DOUBLE_EQ(a.mean_coordination, 1.0);
  EXPECT_DOUBLE_EQ(a.zero_contact_fraction, 0.0);
  EXPECT_DOUBLE_EQ(a.rattler_fraction, 1.0);
  // Net forces 2F, pair forces from both sides 2F: C = 1.
  EXPECT_NEAR(a.cundall, 1.0, 1e-12);
  // Eq. 2.19: sum F r / (3 V) = (1/600) 0.99 / 3000.
  EXPECT_NEAR(a.virial_pressure, 0.99 / 600.0 / 3000.0, 1e-18);
  EXPECT_NEAR(a.packing_fraction, 2 * kPi / 6.0 / 1000.0, 1e-15);
  EXPECT_EQ(a.kinetic_energy, 0.0);
}

TEST(PackingMonitor, BalancedMiddleSphereHalvesTheCundallParameter) {
  const auto cell = geometry::PeriodicCell::cube(10.0);
  const auto atoms = atoms_at({{2, 2, 2}, {2.99, 2, 2}, {3.98, 2, 2}}, {1, 1, 1});
  const PackingAnalysis a = analyse_packing(cell, atoms, hertz());
  // Net |F|, 0, |F|; pairs 2 (F + F): C = 2F / 4F.
  EXPECT_NEAR(a.cundall, 0.5, 1e-12);
  EXPECT_EQ(a.contact_counts, (std::vector<int>{1, 2, 1}));
}

TEST(PackingMonitor, DampingOpposesTheApproach) {
  const auto cell = geometry::PeriodicCell::cube(10.0);
  auto atoms = atoms_at({{2, 2, 2}, {2.99, 2, 2}}, {1, 1});
  atoms.velocities = {{0.01, 0, 0}, {-0.01, 0, 0}};
  const PackingAnalysis a = analyse_packing(cell, atoms, hertz());
  // Approaching at 0.02: F = 1/600 + alpha sqrt(4/3 m* E* a) 0.02 with
  // alpha from Eq. 2.9, m* = pi/12, a = sqrt(R* delta) = 0.05.
  const double alpha = physics::tsuji_damping_factor(0.1);
  const double eta = alpha * std::sqrt(4.0 / 3.0 * (kPi / 12.0) * 2.5 * 0.05);
  EXPECT_NEAR(a.contact_force[0], 1.0 / 600.0 + eta * 0.02, 1e-15);
  // KE = 2 * 1/2 (pi/6) 1e-4.
  EXPECT_NEAR(a.kinetic_energy, kPi / 6.0 * 1e-4, 1e-18);
  EXPECT_NEAR(a.max_speed, 0.01, 1e-15);
}

TEST(PackingMonitor, ContactAcrossTheBoundaryOfATiltedCell) {
  const geometry::PeriodicCell cell({0, 0, 0}, {10, 10, 10, 2.5, -1.5, 1.0});
  // x = 0.2 and x = 9.21 along the a axis: 0.99 apart through the boundary.
  const auto atoms = atoms_at({{0.2, 0, 0}, {9.21, 0, 0}}, {1, 1});
  const PackingAnalysis a = analyse_packing(cell, atoms, hertz());
  ASSERT_EQ(a.lists.contacts.size(), 1u);
  EXPECT_NEAR(a.lists.contacts[0].overlap, 0.01, 1e-12);
  EXPECT_NEAR(a.contact_force[0], 1.0 / 600.0, 1e-14);
  EXPECT_NEAR(a.cundall, 1.0, 1e-12);
}

// A bonded pair just inside the tear-off gap delta_c pulls with the JKR
// tear-off force 5/9 F_c, F_c = 3 pi gamma R* (gamma per surface):
// 5/9 * 3 pi * 0.01 * 0.25 = 0.0130900; delta_c = 3/4 (pi^2 (2 gamma)^2 R* /
// E*^2)^(1/3) = 0.0405385. Near -delta_c the contact radius goes as the
// square root of the distance to it, so a gap 1e-11 delta_c short of it
// is within about 1e-5 F_c of the landmark. Guards the bonded branch against a
// wrong sign of the gap, a Hertz force (zero there) or the pull-off force.
TEST(PackingMonitor, BondedForceAtTheTearOffGapIsFiveNinthsOfThePullOffForce) {
  ContactSettings jkr = hertz();
  jkr.model = ContactModel::Jkr;
  jkr.surface_energy = 0.01;
  const double reach = 0.04053851535095236;
  const auto cell = geometry::PeriodicCell::cube(20.0);
  const auto atoms = atoms_at({{2, 2, 2}, {3 + reach * (1 - 1e-11), 2, 2}}, {1, 1});
  const PackingAnalysis a = analyse_packing(cell, atoms, jkr);
  EXPECT_TRUE(a.lists.contacts.empty());
  ASSERT_EQ(a.lists.near_pairs.size(), 1u);
  ASSERT_EQ(a.bonded_force.size(), 1u);
  EXPECT_NEAR(a.bonded_force[0], -0.013089969389957, 3e-5 * 0.0235619449019);
  // Just outside the gap: no bond.
  const auto apart = atoms_at({{2, 2, 2}, {3 + reach * (1 + 1e-9), 2, 2}}, {1, 1});
  EXPECT_TRUE(analyse_packing(cell, apart, jkr).lists.near_pairs.empty());
}

TEST(PackingMonitor, JkrPairsWithinTearOffAreBondedNotContacts) {
  ContactSettings jkr = hertz();
  jkr.model = ContactModel::Jkr;
  jkr.surface_energy = 0.01;
  const physics::JkrContact c{0.01, 0.25, 2.5};
  const double reach = physics::jkr_critical_overlap(c);  // 0.04054 (docs/contact-models.md)
  const auto cell = geometry::PeriodicCell::cube(20.0);
  // A pair at gap reach / 2 and a pair at gap 2 reach.
  const auto atoms = atoms_at(
      {{2, 2, 2}, {3 + 0.5 * reach, 2, 2}, {2, 8, 2}, {3 + 2 * reach, 8, 2}}, {1, 1, 1, 1});
  const PackingAnalysis a = analyse_packing(cell, atoms, jkr);
  EXPECT_TRUE(a.lists.contacts.empty());
  ASSERT_EQ(a.lists.near_pairs.size(), 1u);
  EXPECT_EQ(a.lists.near_pairs[0].j, 1u);
  EXPECT_NEAR(a.bonded_force[0], physics::jkr_normal_force(c, -0.5 * reach), 1e-15);
  EXPECT_LT(a.bonded_force[0], 0.0);  // tensile
  EXPECT_DOUBLE_EQ(a.zero_contact_fraction, 1.0);
  EXPECT_NEAR(a.cundall, 1.0, 1e-12);
}

// The same pair at gap reach / 2, now with the pair style's contact memory:
// a pair the memory does not hold never touched, and ppipe/jkr applies no
// force to it (hysteresis, Fig. 2.1), so neither may the monitor; a held one
// pulls as before. Guards against the geometric rule "within delta_c is
// bonded" coming back for states gathered from LAMMPS.
TEST(PackingMonitor, OnlyPairsInTheContactMemoryAreBonded) {
  ContactSettings jkr = hertz();
  jkr.model = ContactModel::Jkr;
  jkr.surface_energy = 0.01;
  const physics::JkrContact c{0.01, 0.25, 2.5};
  const double reach = physics::jkr_critical_overlap(c);
  const auto cell = geometry::PeriodicCell::cube(20.0);
  auto atoms = atoms_at({{2, 2, 2}, {3 + 0.5 * reach, 2, 2}}, {1, 1});

  atoms.adhesive_memory = std::vector<AtomPair>{};
  const PackingAnalysis apart = analyse_packing(cell, atoms, jkr);
  EXPECT_TRUE(apart.lists.near_pairs.empty());
  EXPECT_TRUE(apart.bonded_force.empty());
  EXPECT_EQ(apart.virial_pressure, 0.0);  // at rest, no force
  for (const auto& f : apart.net_force) EXPECT_EQ(geometry::norm(f), 0.0);

  atoms.adhesive_memory = std::vector<AtomPair>{{0, 1}};
  const PackingAnalysis held = analyse_packing(cell, atoms, jkr);
  ASSERT_EQ(held.bonded_force.size(), 1u);
  EXPECT_NEAR(held.bonded_force[0], physics::jkr_normal_force(c, -0.5 * reach), 1e-15);
  EXPECT_LT(held.virial_pressure, 0.0);  // tension
}

TEST(PackingMonitor, NonFiniteStateIsFlagged) {
  const auto cell = geometry::PeriodicCell::cube(10.0);
  auto atoms = atoms_at({{2, 2, 2}, {5, 5, 5}}, {1, 1});
  atoms.velocities[1][2] = std::nan("");
  EXPECT_FALSE(analyse_packing(cell, atoms, hertz()).finite);
}

}  // namespace
}  // namespace ppipe::lammps
