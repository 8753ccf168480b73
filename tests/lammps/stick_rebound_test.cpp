// Stick and rebound of a head-on collision of two unit spheres (thesis
// Appendix A.1-A.2). Without damping the JKR first-contact loss W decides:
// below v_s = sqrt(2 W / m*) the spheres stay together, above it they part
// with v_out^2 = v^2 - v_s^2. The project's model runs under both
// neighbour-list styles.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stages/lammps/contact_model_commands.h"
#include "stages/lammps/two_sphere_scene.h"
#include "stages/physics/contact_mechanics.h"
#include "tests/lammps/neighbor_style_param.h"

namespace ppipe::lammps {
namespace {

namespace physics = ppipe::physics;

// The thesis's surface energy, gamma = 5/2 (1e-2 / A)^(3/2) = 4.59e-4
// (the thesis authors' scripts): v_s = 6.5e-3 for two unit spheres.
const double kGamma = physics::surface_energy_for_relative_overlap(5.0, 1e-2);
const physics::JkrContact kUnitSpheres{kGamma, 0.25, 2.5};
const double kMassStar =
    physics::effective_mass(physics::sphere_mass(1, 1), physics::sphere_mass(1, 1));
const double kStickingVelocity = physics::jkr_sticking_velocity(kUnitSpheres, kMassStar);

CollisionOutcome collide_at(const std::string& pair_commands, double speed_over_vs,
                            NeighborStyle style = NeighborStyle::Multi) {
  TwoSphereSetup setup;
  setup.pair_commands = pair_commands;
  setup.neighbor_style = style;
  setup.timestep = 0.005;  // a collision near v_s lasts ~ 8 time units
  TwoSphereScene scene(setup);
  const double release = physics::jkr_critical_overlap(kUnitSpheres) * (1.0 + 1e-6);
  return scene.collide(speed_over_vs * kStickingVelocity, release, 150.0);
}

ContactMaterial material(double restitution) {
  return ContactMaterial{5.0, 0.0, restitution, kGamma};
}

class AdhesiveModelStickRebound : public ::testing::TestWithParam<NeighborStyle> {};

TEST_P(AdhesiveModelStickRebound, UndampedSticksBelowAndReboundsAboveTheStickingVelocity) {
  const std::string commands = adhesive_pair_commands(material(1.0));
  EXPECT_TRUE(collide_at(commands, 0.9, GetParam()).stuck);
  for (double ratio : {1.25, 2.0, 5.0}) {
    const CollisionOutcome out = collide_at(commands, ratio, GetParam());
    ASSERT_FALSE(out.stuck) << ratio;
    const double expected = std::sqrt(1.0 - 1.0 / (ratio * ratio));
    RecordProperty("v_out_over_v_in_at_" + std::to_string(ratio),
                   std::to_string(out.restitution()));
    EXPECT_NEAR(out.restitution(), expected, 0.01) << "v / v_s = " << ratio;
  }
}

// The installed JKR loses only W' = 0.494 W, so its sticking velocity is
// sqrt(0.494) v_s = 0.70 v_s: at 0.9 v_s it rebounds.
TEST(InstalledJkrStickRebound, ReboundsBelowTheJkrStickingVelocity) {
  const CollisionOutcome out = collide_at(installed_jkr_pair_commands(material(1.0)), 0.9);
  ASSERT_FALSE(out.stuck);
  const double expected = std::sqrt(1.0 - 0.494 / 0.81);
  RecordProperty("v_out_over_v_in_at_0.9", std::to_string(out.restitution()));
  EXPECT_NEAR(out.restitution(), expected, 0.02);
}

// With the thesis's damping (e = 0.1 through Eq. 2.9) the viscous loss adds
// to W (Appendix A.2): two unit spheres then stick below 13.4 v_s (measured
// by bisection; 11.3 v_s with the installed JKR), so they still stick at
// the thesis's 10 v_s and part at 20 v_s, with e = 0.10.
TEST_P(AdhesiveModelStickRebound, DampingRaisesTheStickingVelocity) {
  const std::string commands = adhesive_pair_commands(material(0.1));
  EXPECT_TRUE(collide_at(commands, 10.0, GetParam()).stuck);
  const CollisionOutcome fast = collide_at(commands, 20.0, GetParam());
  ASSERT_FALSE(fast.stuck);
  RecordProperty("restitution_at_20_v_s", std::to_string(fast.restitution()));
  EXPECT_NEAR(fast.restitution(), 0.104, 0.01);
}

INSTANTIATE_TEST_SUITE_P(NeighborStyles, AdhesiveModelStickRebound, both_neighbor_styles(),
                         neighbor_style_test_name);

}  // namespace
}  // namespace ppipe::lammps
