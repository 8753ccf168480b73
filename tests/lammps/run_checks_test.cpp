// The driver's per-check decisions as plain functions: guards, the
// exploding-energy limit, the reasons a halted chunk gives, the row and
// the exit report.
#include "stages/lammps/run_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ppipe::lammps {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RunChecks, ExplodingKineticEnergyOfTheThesisMaterial) {
  // Two unit spheres, E* = 2.5, overlap 0.1 * 0.5 = 0.05: v^2 = 16 E*
  // sqrt(R*) delta^(5/2) / (15 m*) = 20 * 5.5902e-4 / (15 pi / 12) = 2.8471e-3,
  // so a unit of mass carries 1.4235e-3 (the 200-particle test scenes, mass
  // ~1750, printed a limit of 2.49).
  const double per_mass = exploding_kinetic_energy(1.0, 1.0, 2.5, 0.1);
  EXPECT_NEAR(per_mass, 0.5 * 20.0 * std::pow(0.05, 2.5) / (15.0 * kPi / 12.0), 1e-15);
  EXPECT_NEAR(per_mass, 1.4235e-3, 1e-7);
  EXPECT_NEAR(exploding_kinetic_energy(1750.0, 1.0, 2.5, 0.1), 2.49, 0.01);
}

TEST(RunChecks, GuardsNameStepAndCause) {
  EXPECT_FALSE(lost_atoms(100, 200, 200));
  EXPECT_EQ(*lost_atoms(100, 195, 200), "lost atoms at step 100: 195 of 200 left");
  PackingAnalysis a;
  a.max_relative_overlap = 0.05;
  EXPECT_FALSE(unstable_state(5, true, 1e-6, a, 0.1));
  EXPECT_TRUE(unstable_state(5, false, 1e-6, a, 0.1));
  EXPECT_TRUE(unstable_state(5, true, std::nan(""), a, 0.1));
  a.max_relative_overlap = 0.2;
  EXPECT_NE(unstable_state(5, true, 1e-6, a, 0.1)->find("simulation unstable"), std::string::npos);
  EXPECT_TRUE(final_overlap_too_large(7, a, 1e-2));
  a.max_relative_overlap = 0.009;
  EXPECT_FALSE(final_overlap_too_large(7, a, 1e-2));
}

TEST(RunChecks, HaltReasonTellsLostAtomsCellAndSpeedApart) {
  GatheredAtoms atoms;
  atoms.diameters = {1.0, 1.0};
  atoms.velocities = {{1.0, 0, 0}, {0, 0, 0}};
  atoms.positions = {{0, 0, 0}, {1, 1, 1}};
  HaltLimits limits{200.0, 100.0, 0.1, 0.1};
  EXPECT_NE(halt_reason(9, 0.5, atoms, true, 250.0, limits).find("2.5 times its start volume 100"),
            std::string::npos);
  // KE = 1/2 (pi/6) 1 = 0.2618 above the 0.1 limit.
  EXPECT_NE(halt_reason(9, 0.5, atoms, true, 90.0, limits).find("kinetic energy reached 0.262"),
            std::string::npos);
  atoms.diameters[1] = 0.0;  // missing from the gather
  EXPECT_NE(halt_reason(9, 0.5, atoms, true, 90.0, limits).find("atoms were lost"),
            std::string::npos);
  EXPECT_EQ(halt_reason(9, 0.5, atoms, true, 90.0, limits).rfind("simulation unstable at step 9", 0),
            0u);
}

TEST(RunChecks, RowUsesLammpsPressureForThePressureRatio) {
  DriverState state;
  state.step = 500;
  state.time = 12.5;
  state.timestep = 0.025;
  PackingAnalysis a;
  a.kinetic_energy = 3.0;
  a.volume = 4.0;
  a.virial_pressure = 0.7;
  const TimeSeriesRow row = time_series_row(state, a, 0.5, {4, 0, 0, 0, 1, 0, 0, 0, 1});
  EXPECT_DOUBLE_EQ(row.pressure_ratio, 1.0);  // 2 * 3 / (3 * 4 * 0.5)
  EXPECT_EQ(row.pressure, 0.5);
  EXPECT_EQ(row.virial_pressure, 0.7);
  EXPECT_EQ(row.step, 500);
  const CriterionValues first = criterion_values(row, a, state);
  EXPECT_TRUE(std::isinf(first.coordination_change));  // no previous check
  state.has_previous = true;
  state.previous_mean_coordination = 4.0;
  a.mean_coordination = 5.0;
  EXPECT_DOUBLE_EQ(criterion_values(row, a, state).coordination_change, 0.25);
}

// With checks every 5000 steps and a change window of 25 000, the change at
// step 30 000 is against the row at step 5000, not the previous check's
// (25 000): Z went 4.0 (step 5000) -> 4.9 (25 000) -> 5.0 (30 000), a
// change of 0.25 over the window and of 0.02 since the previous check.
// Without the window the criterion would see 0.02 and hold five times
// sooner than at the thesis's check interval.
TEST(RunChecks, ChangeCriteriaCompareOverTheWindow) {
  DriverState state;
  state.has_previous = true;
  state.previous_mean_coordination = 4.9;
  state.previous_rattler_fraction = 0.5;
  const double z_at[] = {3.0, 4.0, 4.5, 4.7, 4.8, 4.9};  // steps 0, 5000, ..., 25 000
  for (int k = 0; k < 6; ++k) {
    TimeSeriesRow r;
    r.step = 5000 * k;
    r.mean_coordination = z_at[k];
    r.rattler_fraction = k == 1 ? 0.4 : 0.5;
    state.rows.push_back(r);
  }
  PackingAnalysis a;
  a.mean_coordination = 5.0;
  a.rattler_fraction = 0.5;
  TimeSeriesRow now;
  now.step = 30000;
  state.rows.push_back(now);  // the driver records the row before judging it
  const CriterionValues windowed = criterion_values(now, a, state, 25000);
  EXPECT_DOUBLE_EQ(windowed.coordination_change, 0.25);
  EXPECT_DOUBLE_EQ(windowed.rattler_fraction_change, 0.25);  // 0.4 -> 0.5
  const CriterionValues previous = criterion_values(now, a, state, 0);
  EXPECT_NEAR(previous.coordination_change, 0.1 / 4.9, 1e-15);
  // Before a whole window has passed there is nothing to compare with.
  now.step = 20000;
  EXPECT_TRUE(std::isinf(criterion_values(now, a, state, 25000).coordination_change));
}

TEST(RunChecks, ExitReportMarksWhatHeldAndWhatFired) {
  const ExitRule rule = {{{Criterion::Cundall, 0.01}, {Criterion::PressureRatio, 1e-3}},
                         Combination::All};
  CriterionValues values;
  values.cundall = 0.005;
  values.pressure_ratio = std::numeric_limits<double>::infinity();
  ExitDecision decision;
  decision.satisfied = {Criterion::Cundall};
  const auto report = criteria_report(rule, decision, values);
  ASSERT_EQ(report.size(), 2u);
  EXPECT_EQ(report[0]["criterion"], "cundall");
  EXPECT_EQ(report[0]["value"], 0.005);
  EXPECT_EQ(report[0]["satisfied"], true);
  EXPECT_EQ(report[0]["fired"], false);
  EXPECT_TRUE(report[1]["value"].is_null());  // +inf does not go into JSON
}

}  // namespace
}  // namespace ppipe::lammps
