// The adhesion monitor and ppipe/jkr agree on which pairs pull: the
// monitor takes the bonded pairs from the style's contact memory, gathered
// from the running LAMMPS (lammps_snapshot.h), not from the gap alone.
// Two unit spheres under ppipe/jkr: brought to a gap of delta_c / 2 without
// ever touching, neither the style nor the monitor has a force; brought
// into contact and pulled back to the same gap, both pull, with the same
// force.
#include <gtest/gtest.h>

#include <cmath>

#include "stages/lammps/contact_model_commands.h"
#include "stages/lammps/lammps_snapshot.h"
#include "stages/lammps/packing_monitor.h"
#include "stages/lammps/two_sphere_scene.h"
#include "stages/physics/contact_mechanics.h"

namespace ppipe::lammps {
namespace {

constexpr double kGamma = 0.01;  // delta_c = 0.0405 for unit spheres, E* = 2.5
const physics::JkrContact kUnitSpheres{kGamma, 0.25, 2.5};
const ContactMaterial kElasticAdhesive{5.0, 0.0, 1.0, kGamma};

ContactSettings jkr_settings() {
  ContactSettings s;
  s.model = ContactModel::Jkr;
  s.youngs_modulus = 5.0;
  s.poisson_ratio = 0.0;
  s.restitution = 1.0;
  s.surface_energy = kGamma;
  return s;
}

TEST(AdhesiveMemoryMonitor, APairThatNeverTouchedHasNoForceInTheStyleOrTheMonitor) {
  TwoSphereSetup setup;
  setup.pair_commands = adhesive_pair_commands(kElasticAdhesive);
  setup.timestep = 0.01;
  TwoSphereScene scene(setup);
  const double dc = physics::jkr_critical_overlap(kUnitSpheres);

  // Approach from a gap of 2 delta_c to delta_c / 2: never touching.
  const auto approach = scene.sweep(-2.0 * dc, -0.5 * dc, 1e-3, 50);
  for (const auto& s : approach) EXPECT_EQ(s.normal_force, 0.0) << s.overlap;
  scene.session().command("run 0 post no");
  const LammpsSnapshot untouched = gather_snapshot(scene.session().handle());
  ASSERT_TRUE(untouched.atoms.adhesive_memory.has_value());
  EXPECT_TRUE(untouched.atoms.adhesive_memory->empty());
  const PackingAnalysis apart = analyse_packing(untouched.cell, untouched.atoms, jkr_settings());
  EXPECT_TRUE(apart.lists.contacts.empty());
  EXPECT_TRUE(apart.lists.near_pairs.empty());
  for (const auto& f : apart.net_force) EXPECT_EQ(geometry::norm(f), 0.0);
  EXPECT_EQ(scene.session().force(2)[0], 0.0);

  // Into contact (overlap delta_c / 2), then back to the same gap: the
  // contact holds down to -delta_c, so the style pulls, and so does the
  // monitor, by the same force.
  scene.sweep(-0.5 * dc, 0.5 * dc, 1e-3, 50);
  scene.sweep(0.5 * dc, -0.5 * dc, 1e-3, 50);
  scene.session().command("run 0 post no");
  const LammpsSnapshot held = gather_snapshot(scene.session().handle());
  ASSERT_TRUE(held.atoms.adhesive_memory.has_value());
  ASSERT_EQ(held.atoms.adhesive_memory->size(), 1u);
  EXPECT_EQ(held.atoms.adhesive_memory->front(), (AtomPair{0, 1}));
  const PackingAnalysis bonded = analyse_packing(held.cell, held.atoms, jkr_settings());
  ASSERT_EQ(bonded.bonded_force.size(), 1u);
  const double style_force_on_2 = scene.session().force(2)[0];  // along +x: repulsive > 0
  EXPECT_LT(style_force_on_2, 0.0);
  EXPECT_NEAR(bonded.bonded_force[0], style_force_on_2, 1e-9 * std::abs(style_force_on_2));
  // And the closed form on the tensile branch at the sphere distance held.
  const double overlap = bonded.lists.near_pairs[0].overlap;
  EXPECT_NEAR(overlap, -0.5 * dc, 0.02 * dc);
  EXPECT_NEAR(bonded.bonded_force[0], physics::jkr_normal_force(kUnitSpheres, overlap),
              1e-6 * physics::jkr_pull_off_force(kUnitSpheres));
}

}  // namespace
}  // namespace ppipe::lammps
