// Stage `packing`: a hand-built configuration across the periodic
// boundaries of a tilted cell gives exactly the expected contacts, bonded
// pairs, coordination numbers, overlaps and packing fraction.
#include "stages/packing_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stages/contact_artifact.h"
#include "stages/geometry/periodic_cell.h"
#include "store/hdf5_artifact.h"
#include "tests/unit/analysis_stage_support.h"

namespace ppipe::stages {
namespace {

using geometry::add;
using geometry::Vec3;
using testing::scalar;
using testing::StageRun;

constexpr double kPi = 3.14159265358979323846;

// Cell lx = 8, ly = 9, lz = 10, xy = 2.5, xz = -3, yz = 1, corner
// (0.5, -1, 2). P0 (d = 2) sits near the cell's a = 0 and c = 1 faces.
//   P1 (d = 2)   at P0 + (-1.8, 0, 0) + a:   distance 1.8, overlap 0.2
//   P2 (d = 1)   at P0 + (0, 0, 1.45) - c:   distance 1.45, overlap 0.05
//                (crossing c shifts x and y by the tilts -3 and 1)
//   P3 (d = 0.5) at P0 + (0, 0, -1.27):      gap 0.02, R* = 0.2
//   P4 (d = 1)   far from all (>= 3 away).
// The other pairs are >= 2.2 apart (P1-P2 2.29, P1-P3 2.20, P2-P3 2.72).
ParticleState hand_built() {
  const geometry::CellShape shape{8, 9, 10, 2.5, -3, 1};
  const geometry::PeriodicCell cell({0.5, -1.0, 2.0}, shape);
  const Vec3 p0 = cell.to_cartesian({0.05, 0.5, 0.95});
  const Vec3 p1 = add(add(p0, {-1.8, 0, 0}), cell.a());
  const Vec3 p2 = geometry::subtract(add(p0, {0, 0, 1.45}), cell.c());
  const Vec3 p3 = add(p0, {0, 0, -1.27});
  const Vec3 p4 = cell.to_cartesian({0.5, 0.3, 0.4});
  return testing::particle_state({8, 2.5, -3, 0, 9, 1, 0, 0, 10}, {0.5, -1.0, 2.0},
                                 {p0, p1, p2, p3, p4}, {2.0, 2.0, 1.0, 0.5, 1.0}, {0, 0, 1, 1, 1},
                                 {"API", "filler"});
}

// JKR tear-off gap delta_c = a0^2 / (2 6^(1/3) R*), a0 = (9 pi gamma R*^2 / E*)^(1/3).
double tear_off_gap(double gamma, double effective_radius, double effective_modulus) {
  const double a0 =
      std::cbrt(9 * kPi * gamma * effective_radius * effective_radius / effective_modulus);
  return a0 * a0 / (2 * std::cbrt(6.0) * effective_radius);
}

TEST(PackingStage, HandBuiltContactsAcrossTiltedBoundaries) {
  const PackingStage stage;
  StageRun run(stage);
  run.set_packing(hand_built());
  const StageResult result = run.run();
  EXPECT_EQ(scalar(result, "n_total"), 5);
  EXPECT_DOUBLE_EQ(scalar(result, "cell_volume"), 720.0);
  EXPECT_NEAR(scalar(result, "phi"), kPi / 6 * (8 + 8 + 1 + 0.125 + 1) / 720.0, 1e-15);
  EXPECT_EQ(scalar(result, "contacts"), 2);
  // Counts 2, 1, 1, 0, 0: Z = 4/5, nobody reaches 4 contacts.
  EXPECT_DOUBLE_EQ(scalar(result, "Z"), 0.8);
  EXPECT_DOUBLE_EQ(scalar(result, "Z_nr"), 0.0);
  EXPECT_DOUBLE_EQ(scalar(result, "rattler_fraction"), 1.0);
  EXPECT_DOUBLE_EQ(scalar(result, "zero_contact_fraction"), 0.4);
  // Relative overlaps delta / min(r): 0.2 / 1 and 0.05 / 0.5; the 99th
  // percentile lies at rank 0.99 between them.
  EXPECT_NEAR(scalar(result, "max_relative_overlap"), 0.2, 1e-12);
  EXPECT_NEAR(scalar(result, "relative_overlap_p99"), 0.1 + 0.99 * 0.1, 1e-12);
  // Adhesion off (empty section): no bonded pairs, and the "with bonded"
  // numbers agree.
  EXPECT_EQ(scalar(result, "bonded_pairs"), 0);
  EXPECT_DOUBLE_EQ(scalar(result, "Z_with_bonded"), 0.8);
  EXPECT_NEAR(testing::component_scalar(result, 1, "phi"), kPi / 6 * 2.125 / 720.0, 1e-15);

  store::Hdf5Reader in(run.output(kContactFileName));
  EXPECT_EQ(in.read_ints("contacts/pairs"), (std::vector<std::int32_t>{0, 1, 0, 2}));
  const auto overlap = in.read_doubles("contacts/overlap");
  EXPECT_NEAR(overlap[0], 0.2, 1e-12);
  EXPECT_NEAR(overlap[1], 0.05, 1e-12);
  // The separation is wrap(r_j) + H n - wrap(r_i): P1 lies inside the cell
  // at P0 - 1.8 x + a, so P0 touches its image n = (-1, 0, 0); P2 lies at
  // P0 + 1.45 z - c, so n = (0, 0, 1).
  EXPECT_EQ(in.read_ints("contacts/image"), (std::vector<std::int32_t>{-1, 0, 0, 0, 0, 1}));
  EXPECT_EQ(in.read_ints("particles/contact_count"), (std::vector<std::int32_t>{2, 1, 1, 0, 0}));
  EXPECT_EQ(in.shape("bonded/pairs"), (std::vector<std::uint64_t>{0, 2}));
}

TEST(PackingStage, RattlerThresholdIsAParameter) {
  const PackingStage stage;
  StageRun run(stage);
  run.set_packing(hand_built());
  run.param("rattler_contacts") = 2;
  const StageResult result = run.run();
  EXPECT_DOUBLE_EQ(scalar(result, "Z_nr"), 2.0);  // only P0 has >= 2
  EXPECT_DOUBLE_EQ(scalar(result, "rattler_fraction"), 0.8);
  // Pruned at 2: P1 and P2 go, then P0 has none left; nothing remains.
  EXPECT_EQ(scalar(result, "pruned_contacts"), 0);
  EXPECT_EQ(scalar(result, "isostatic_excess"), 0);

  // At 1 contact, P0-P2 and both contacts stay: 2 - (3 (3 - 1) + 1) = -5.
  StageRun one(stage);
  one.set_packing(hand_built());
  one.param("rattler_contacts") = 1;
  const StageResult kept = one.run();
  EXPECT_EQ(scalar(kept, "pruned_contacts"), 2);
  EXPECT_EQ(scalar(kept, "isostatic_excess"), -5);
}

TEST(PackingStage, BondedPairsWithGivenJkrParameters) {
  // E* = E / 2 = 2.5. P0-P3: R* = 1 * 0.25 / 1.25 = 0.2, gap 0.02.
  ASSERT_GT(tear_off_gap(0.01, 0.2, 2.5), 0.02);   // 0.0376: bonded
  ASSERT_LT(tear_off_gap(0.001, 0.2, 2.5), 0.02);  // 0.0081: not bonded
  const PackingStage stage;
  {
    StageRun run(stage);
    run.set_packing(hand_built());
    run.param("bonded_pairs") = "given";
    run.param("bonded_surface_energy") = 0.01;
    const StageResult result = run.run();
    EXPECT_EQ(scalar(result, "contacts"), 2);
    EXPECT_EQ(scalar(result, "bonded_pairs"), 1);
    EXPECT_DOUBLE_EQ(scalar(result, "Z_with_bonded"), 6.0 / 5);
    EXPECT_DOUBLE_EQ(scalar(result, "zero_contact_fraction_with_bonded"), 0.2);
    EXPECT_DOUBLE_EQ(scalar(result, "Z"), 0.8);  // bonded pairs are not contacts
    store::Hdf5Reader in(run.output(kContactFileName));
    EXPECT_EQ(in.read_ints("bonded/pairs"), (std::vector<std::int32_t>{0, 3}));
    EXPECT_NEAR(in.read_doubles("bonded/gap")[0], 0.02, 1e-12);
  }
  {
    StageRun run(stage);
    run.set_packing(hand_built());
    run.param("bonded_pairs") = "given";
    run.param("bonded_surface_energy") = 0.001;
    EXPECT_EQ(scalar(run.run(), "bonded_pairs"), 0);
  }
  {
    StageRun run(stage);
    run.set_packing(hand_built());
    run.param("bonded_pairs") = "given";  // but no surface energy
    EXPECT_THROW(run.run(), StageFailure);
  }
}

TEST(PackingStage, BondedPairsFollowTheAdhesionSection) {
  // Eq. A.1 as stage adhere applies it: gamma = E/2 (eps / A)^(3/2), with
  // A = (12 pi)^(2/3) / (2 6^(1/3)) = 3.094. With eps = 0.1 and E = 5:
  // gamma = 0.0145, delta_c(R* = 0.2) = 0.048 > 0.02, so P0-P3 is bonded.
  const double a = std::pow(12 * kPi, 2.0 / 3.0) / (2 * std::cbrt(6.0));
  const double gamma = 2.5 * std::pow(0.1 / a, 1.5);
  ASSERT_GT(tear_off_gap(gamma, 0.2, 2.5), 0.02);
  const nlohmann::json adhesion = {{"enabled", true},
                                   {"surface_energy", nullptr},
                                   {"youngs_modulus", 5.0},
                                   {"poisson_ratio", 0.0},
                                   {"surface_energy_modulus", "youngs"},
                                   {"equilibrium_relative_overlap", 0.1}};
  const PackingStage stage;
  {
    StageRun run(stage);
    run.set_packing(hand_built());
    run.context().params["adhesion"] = adhesion;
    const StageResult result = run.run();
    EXPECT_NEAR(scalar(result, "bonded_surface_energy"), gamma, 1e-12);
    EXPECT_EQ(scalar(result, "bonded_pairs"), 1);
  }
  {
    // Adhesion off: the packing is not an adhered one, no bonded pairs.
    StageRun run(stage);
    run.set_packing(hand_built());
    run.context().params["adhesion"] = adhesion;
    run.context().params["adhesion"]["enabled"] = false;
    EXPECT_EQ(scalar(run.run(), "bonded_pairs"), 0);
  }
  {
    StageRun run(stage);
    run.set_packing(hand_built());
    run.context().params["adhesion"] = adhesion;
    run.param("bonded_pairs") = "none";
    EXPECT_EQ(scalar(run.run(), "bonded_pairs"), 0);
  }
}

}  // namespace
}  // namespace ppipe::stages
