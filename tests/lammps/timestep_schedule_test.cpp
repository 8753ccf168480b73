// The timestep schedule of the LAMMPS stages (Sec. 3.1, Eq. 3.1, and the
// numbers of the thesis authors' published scripts).
#include "stages/lammps/timestep_schedule.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stages/physics/contact_mechanics.h"
#include "stages/physics/equilibrium_criteria.h"

namespace ppipe::lammps {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEStar = 2.5;  // E = 5, nu = 0

TEST(TimestepSchedule, ThesisInitialTimestep) {
  // dt0 = 2.865 / 40 (pi^2/18 / (2 * 0.5 * 2.5^2))^(1/5)
  //     = 0.0716250 * (0.548311 / 6.25)^0.2 = 0.0716250 * 0.614648 = 0.044024
  // (the value LAMMPS printed in the 200-particle runs: 0.044024464).
  const TimestepSchedule s;
  const double dt = scheduled_timestep(s, kEStar, 0, 123.0);  // speed ignored: assumed 0.5
  EXPECT_NEAR(dt, 2.865 / 40.0 * std::pow(kPi * kPi / 18.0 / 6.25, 0.2), 1e-12);
  EXPECT_NEAR(dt, 0.044024, 1e-6);
  // From initial_steps on: T = 10 at the measured speed.
  EXPECT_NEAR(scheduled_timestep(s, kEStar, 100000, 0.5), 4.0 * dt, 1e-12);
}

TEST(TimestepSchedule, UpdatesAtTheEndOfTheInitialPeriodThenEveryInterval) {
  const TimestepSchedule s;  // 100 000 initial, then every 25 000
  EXPECT_FALSE(timestep_update_due(s, 0));
  EXPECT_FALSE(timestep_update_due(s, 25000));
  EXPECT_FALSE(timestep_update_due(s, 75000));
  EXPECT_TRUE(timestep_update_due(s, 100000));
  EXPECT_FALSE(timestep_update_due(s, 110000));
  EXPECT_TRUE(timestep_update_due(s, 125000));
  TimestepSchedule fixed = s;
  fixed.initial_steps = 0;
  fixed.update_interval = 0;
  EXPECT_FALSE(timestep_update_due(fixed, 25000));
}

TEST(TimestepSchedule, ReferenceSpeedResolvesTheStiffestContact) {
  TimestepSchedule s;
  // Relative overlap 1e-2 of unit spheres: delta = 5e-3, the impact speed
  // that reaches it, sqrt(16 E* sqrt(R*) delta^(5/2) / (15 m*)).
  const double contact_speed =
      physics::hertz_impact_speed_for_overlap(kPi / 12.0, 0.25, kEStar, 5e-3);
  EXPECT_NEAR(timestep_reference_speed(s, kEStar, 1e-6, 1e-2), contact_speed, 1e-15);
  // The same by hand: m* = pi/12, R* = 1/4, E* = 2.5, delta = 5e-3:
  //   sqrt(16 * 2.5 * 0.5 * (5e-3)^2.5 / (15 * pi / 12))
  //   = sqrt(20 * 1.76777e-6 / 3.92699) = sqrt(9.00316e-6) = 3.000527e-3.
  // Guards the overlap (half the relative overlap of unit spheres) and the
  // effective mass and radius the schedule hands to the impact speed.
  EXPECT_NEAR(timestep_reference_speed(s, kEStar, 1e-6, 1e-2), 3.0005271472811e-3, 1e-15);
  EXPECT_EQ(timestep_reference_speed(s, kEStar, 0.3, 1e-2), 0.3);  // motion dominates
  s.resolve_contact_stiffness = false;
  EXPECT_EQ(timestep_reference_speed(s, kEStar, 1e-6, 1e-2), 1e-6);
  // Nothing moves and nothing touches: the assumed initial speed, else 1.
  EXPECT_EQ(timestep_reference_speed(s, kEStar, 0.0, 0.0), 0.5);
  s.initial_max_speed = 0.0;
  EXPECT_EQ(timestep_reference_speed(s, kEStar, 0.0, 0.0), 1.0);
}

TEST(TimestepSchedule, ReferenceSpeedResolvesAtLeastTheGivenOverlap) {
  // Adhesion's floor: a packing whose own largest overlap is compress's
  // 8.2e-5 (the stress suite's random recipe 22) must still resolve the
  // JKR equilibrium overlap 1e-2 its contacts are pulled towards.
  TimestepSchedule s;
  s.min_resolved_relative_overlap = 1e-2;
  // The hand value of ReferenceSpeedResolvesTheStiffestContact: overlap 1e-2.
  EXPECT_NEAR(timestep_reference_speed(s, kEStar, 1e-6, 8.2e-5), 3.0005271472811e-3, 1e-15);
  // A larger overlap of the packing's own still wins.
  EXPECT_NEAR(timestep_reference_speed(s, kEStar, 1e-6, 4e-2),
              physics::hertz_impact_speed_for_overlap(kPi / 12.0, 0.25, kEStar, 2e-2), 1e-15);
  // Faster motion (a release) still wins.
  EXPECT_EQ(timestep_reference_speed(s, kEStar, 0.3, 8.2e-5), 0.3);
  // The floor belongs to the stiffness rule: without it, only the speed.
  s.resolve_contact_stiffness = false;
  EXPECT_EQ(timestep_reference_speed(s, kEStar, 1e-6, 8.2e-5), 1e-6);
  // Overlap 1e-2 instead of 8.2e-5: Eq. 3.1's dt scales as v^(-1/5) and the
  // Hertz impact speed as overlap^(5/4), so dt falls by (1e-2/8.2e-5)^(-1/4)
  // = 0.3010 (the probe's dt 0.72 would have been about 0.22).
  s.resolve_contact_stiffness = true;
  s.initial_steps = 0;
  s.initial_max_speed = 0.0;
  TimestepSchedule unfloored = s;
  unfloored.min_resolved_relative_overlap = 0.0;
  const double with_floor =
      scheduled_timestep(s, kEStar, 0, timestep_reference_speed(s, kEStar, 1e-9, 8.2e-5));
  const double without = scheduled_timestep(
      unfloored, kEStar, 0, timestep_reference_speed(unfloored, kEStar, 1e-9, 8.2e-5));
  EXPECT_NEAR(with_floor / without, std::pow(1e-2 / 8.2e-5, -0.25), 1e-12);
}

TEST(TimestepSchedule, AnUpdateAtMostDoublesTheTimestep) {
  TimestepSchedule s;  // max_growth_per_update = 2, no unsettled limit
  const double limit = timestep_growth_limit(s, 0.8);  // a swinging cell changes nothing
  EXPECT_EQ(limit, 2.0);
  EXPECT_EQ(limited_timestep(0.044, 1.19, limit), 0.088);  // the T0 -> T switch, ramped
  EXPECT_EQ(limited_timestep(0.5, 0.7, limit), 0.7);
  EXPECT_EQ(limited_timestep(0.9, 0.3, limit), 0.3);  // lowering is never limited
  EXPECT_EQ(limited_timestep(0.0, 1.19, limit), 1.19);  // the first timestep
  s.max_growth_per_update = 1e9;
  EXPECT_EQ(limited_timestep(0.044, 1.19, timestep_growth_limit(s, 0.0)), 1.19);
}

TEST(TimestepSchedule, TheVolumeRangeIsOverTheSmallestVolume) {
  EXPECT_EQ(relative_volume_range({}), 0.0);
  EXPECT_EQ(relative_volume_range({7.0}), 0.0);
  // The monodisperse cell of docs/stability.md, finding 2: phi 0.20, 0.36,
  // 0.22 at three checks, so volumes in the ratio 1/0.20 : 1/0.36 : 1/0.22.
  EXPECT_NEAR(relative_volume_range({5.0, 1.0 / 0.36, 1.0 / 0.22}), 0.36 / 0.20 - 1.0, 1e-12);
  EXPECT_NEAR(relative_volume_range({100.0, 101.0, 100.5}), 0.01, 1e-12);
}

TEST(TimestepSchedule, ASwingingCellSlowsTheGrowth) {
  TimestepSchedule s;
  s.unsettled_growth_per_update = std::pow(2.0, 0.2);  // twofold per five updates
  s.settled_volume_change = 0.02;
  EXPECT_EQ(timestep_growth_limit(s, 0.8), std::pow(2.0, 0.2));
  EXPECT_EQ(timestep_growth_limit(s, 0.0201), std::pow(2.0, 0.2));
  EXPECT_EQ(timestep_growth_limit(s, 0.02), 2.0);  // at the tolerance: settled
  EXPECT_EQ(timestep_growth_limit(s, 0.0), 2.0);
  EXPECT_EQ(timestep_growth_limit(s, std::nan("")), std::pow(2.0, 0.2));  // not known to be settled
  EXPECT_NEAR(limited_timestep(0.044, 1.19, timestep_growth_limit(s, 0.8)), 0.044 * 1.148698355,
              1e-9);
}

TEST(TimestepSchedule, MeasuredSpeedWhenNoneIsAssumed) {
  TimestepSchedule s;
  s.initial_steps = 0;
  s.initial_max_speed = 0.0;
  EXPECT_NEAR(scheduled_timestep(s, kEStar, 0, 0.02), physics::hertz_timestep(kEStar, 0.02, 10.0),
              1e-15);
  // By hand (Eq. 3.1 with the default divisor 10, unit spheres):
  //   2.865 / 10 * ((pi^2 / 18) / (2 * 0.02 * 2.5^2))^(1/5)
  //   = 0.2865 * (0.548311 / 0.25)^0.2 = 0.2865 * 1.170085 = 0.335229.
  // Guards the divisor and the measured speed reaching the formula.
  EXPECT_NEAR(scheduled_timestep(s, kEStar, 0, 0.02), 0.33522937906392, 1e-13);
}

}  // namespace
}  // namespace ppipe::lammps
