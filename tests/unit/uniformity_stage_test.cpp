// Stage `uniformity`: the shell radii it chooses, the Stange and Hilden
// columns against hand calculations for a small made-up blend, and the
// arrays in uniformity.h5.
#include "stages/uniformity_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stages/physics/random_stream.h"
#include "store/hdf5_artifact.h"
#include "tests/unit/analysis_stage_support.h"

namespace ppipe::stages {
namespace {

using testing::scalar;
using testing::StageRun;

constexpr double kPi = 3.14159265358979323846;

// 40 "API" spheres of d = 1 and 10 "filler" spheres of d = 2 at random in
// a cube of edge 12: solid volumes 40 pi/6 and 80 pi/6, so tau = 1/3 and
// 2/3, phi = 120 (pi/6) / 1728.
ParticleState made_up_blend() {
  physics::RandomStream stream(99);
  std::vector<std::array<double, 3>> positions;
  std::vector<double> diameters;
  std::vector<std::int32_t> components;
  for (int i = 0; i < 50; ++i) {
    positions.push_back(
        {12 * stream.uniform01(), 12 * stream.uniform01(), 12 * stream.uniform01()});
    diameters.push_back(i < 40 ? 1.0 : 2.0);
    components.push_back(i < 40 ? 0 : 1);
  }
  return testing::particle_state({12, 0, 0, 0, 12, 0, 0, 0, 12}, {0, 0, 0}, positions, diameters,
                                 components, {"API", "filler"});
}

TEST(UniformityStage, StangeAndHildenColumnsByHand) {
  const UniformityStage stage;
  StageRun run(stage);
  run.set_packing(made_up_blend());
  run.param("points") = 100;
  const StageResult result = run.run();
  // Defaults: dL = 0.1 (a tenth of the smallest diameter), radii up to half
  // the cube's width, 6: 60 shells.
  EXPECT_EQ(scalar(result, "shells"), 60);
  EXPECT_NEAR(scalar(result, "shell_thickness"), 0.1, 1e-15);
  EXPECT_NEAR(scalar(result, "max_radius"), 6.0, 1e-12);
  const double phi = 120 * kPi / 6 / 1728;
  EXPECT_NEAR(scalar(result, "phi"), phi, 1e-15);

  const auto rows = testing::table(stage, result, "uniformity_curve");
  ASSERT_EQ(rows.size(), 2u * 60u);
  for (const auto& row : rows) {
    const int k = row.at("component").get<int>();
    const double radius = row.at("radius").get<double>();
    const double v_s = 4.0 / 3.0 * kPi * radius * radius * radius;
    EXPECT_NEAR(radius, 0.1 * row.at("shell").get<int>(), 1e-12);
    EXPECT_NEAR(row.at("sample_volume").get<double>(), v_s, 1e-12 * v_s);
    // Stange, monodisperse components (s = 0), v_0 = pi/6, v_1 = 8 pi/6:
    //   API:    ((2/3)/(1/3))^2 (1/3) v_0 + (2/3) v_1 = 10 pi / 9
    //   filler: ((1/3)/(2/3))^2 (2/3) v_1 + (1/3) v_0 = 5 pi / 18
    // each divided by V_s phi.
    const double bracket = k == 0 ? 10 * kPi / 9 : 5 * kPi / 18;
    EXPECT_NEAR(row.at("stange_cov").get<double>(), std::sqrt(bracket / (v_s * phi)), 1e-12);
    // Hilden: V_cell sum d^6 / (V_s (sum d^3)^2) = 1728 / (n V_s) for n
    // equal spheres.
    const double n = k == 0 ? 40 : 10;
    EXPECT_NEAR(row.at("hilden_cov").get<double>(), std::sqrt(1728 / (n * v_s)), 1e-12);
    const double bulk = (k == 0 ? 40 : 80) * kPi / 6 / 1728;
    EXPECT_NEAR(row.at("bulk_concentration").get<double>(), bulk, 1e-15);
    EXPECT_LE(row.at("p10_concentration").get<double>(), row.at("p90_concentration").get<double>());
  }

  // The curve agrees with the recorded samples: mean of V / V_s over points.
  store::Hdf5Reader in(run.output("uniformity.h5"));
  EXPECT_EQ(in.shape("samples/solid_volume"), (std::vector<std::uint64_t>{100, 60, 2}));
  const auto samples = in.read_doubles("samples/solid_volume");
  const auto mean = in.read_doubles("curve/mean_concentration");  // (K, J)
  const std::size_t j = 29, k = 1;                                // R = 3, filler
  double sum = 0.0;
  for (std::size_t m = 0; m < 100; ++m) sum += samples[(m * 60 + j) * 2 + k];
  EXPECT_NEAR(mean[k * 60 + j], sum / 100 / (4.0 / 3.0 * kPi * 27), 1e-12);
  EXPECT_NEAR(rows[60 + j].at("mean_concentration").get<double>(), mean[k * 60 + j], 1e-15);
}

// Twin components: every "A" sphere has a "B" twin of the same diameter at
// the same place, so in any sphere V_A = V_B and A's volume fraction is 1/2
// exactly at every point and radius (a point whose sphere holds no solid
// has no fraction): its COV is 0, while the concentration V_A / V_s varies
// from point to point. A fraction taken against the sphere's volume instead
// of the solid in it, or against another component's solid, fails.
TEST(UniformityStage, VolumeFractionOfTwinComponentsIsExactlyOneHalf) {
  physics::RandomStream stream(7);
  std::vector<std::array<double, 3>> positions;
  std::vector<double> diameters;
  std::vector<std::int32_t> components;
  for (int i = 0; i < 30; ++i) {
    const std::array<double, 3> p = {8 * stream.uniform01(), 8 * stream.uniform01(),
                                     8 * stream.uniform01()};
    const double d = 0.8 + 0.4 * stream.uniform01();
    for (int twin = 0; twin < 2; ++twin) {
      positions.push_back(p);
      diameters.push_back(d);
      components.push_back(twin);
    }
  }
  const UniformityStage stage;
  StageRun run(stage);
  run.set_packing(testing::particle_state({8, 0, 0, 0, 8, 0, 0, 0, 8}, {0, 0, 0}, positions,
                                          diameters, components, {"A", "B"}));
  run.param("points") = 200;
  run.param("shell_count") = 8;
  const StageResult result = run.run();
  const auto rows = testing::table(stage, result, "uniformity_curve");
  ASSERT_EQ(rows.size(), 2u * 8u);
  for (const auto& row : rows) {
    const int shell = row.at("shell").get<int>();
    EXPECT_NEAR(row.at("mean_fraction").get<double>(), 0.5, 1e-12) << shell;
    EXPECT_NEAR(row.at("fraction_cov").get<double>(), 0.0, 1e-12) << shell;
    EXPECT_GT(row.at("cov").get<double>(), 0.05) << shell;
  }
  EXPECT_NEAR(testing::component_scalar(result, 0, "fraction_cov_at_max_radius"), 0.0, 1e-12);
}

// One component: its fraction is 1 wherever there is solid, so its COV and
// Stange's (no other component, (1 - tau) = 0) are both 0.
TEST(UniformityStage, OneComponentHasNoFractionSpread) {
  physics::RandomStream stream(5);
  std::vector<std::array<double, 3>> positions;
  for (int i = 0; i < 40; ++i) {
    positions.push_back({8 * stream.uniform01(), 8 * stream.uniform01(), 8 * stream.uniform01()});
  }
  const UniformityStage stage;
  StageRun run(stage);
  run.set_packing(testing::particle_state({8, 0, 0, 0, 8, 0, 0, 0, 8}, {0, 0, 0}, positions,
                                          std::vector<double>(40, 1.0),
                                          std::vector<std::int32_t>(40, 0), {"only"}));
  run.param("points") = 50;
  run.param("shell_count") = 4;
  const StageResult result = run.run();
  for (const auto& row : testing::table(stage, result, "uniformity_curve")) {
    EXPECT_NEAR(row.at("mean_fraction").get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(row.at("fraction_cov").get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(row.at("stange_cov").get<double>(), 0.0, 1e-12);
  }
}

TEST(UniformityStage, ShellCountAloneSetsTheThickness) {
  const UniformityStage stage;
  StageRun run(stage);
  run.set_packing(made_up_blend());
  run.param("points") = 10;
  run.param("shell_count") = 20;
  run.param("record_samples") = false;
  const StageResult result = run.run();
  EXPECT_NEAR(scalar(result, "shell_thickness"), 0.3, 1e-15);
  store::Hdf5Reader in(run.output("uniformity.h5"));
  EXPECT_FALSE(in.has("samples/solid_volume"));
  EXPECT_EQ(in.read_doubles("radii").size(), 20u);
}

TEST(UniformityStage, PointsFollowTheSeed) {
  const UniformityStage stage;
  auto points_with_seed = [&](std::uint64_t seed) {
    StageRun run(stage);
    run.set_packing(made_up_blend());
    run.param("points") = 5;
    run.param("shell_count") = 3;
    run.context().seed = seed;
    run.run();
    return store::Hdf5Reader(run.output("uniformity.h5")).read_doubles("points");
  };
  EXPECT_EQ(points_with_seed(1), points_with_seed(1));
  EXPECT_NE(points_with_seed(1), points_with_seed(2));
}

TEST(UniformityStage, RadiiBeyondHalfTheCellWidthFail) {
  const UniformityStage stage;
  {
    StageRun run(stage);
    run.set_packing(made_up_blend());
    run.param("max_radius") = 6.5;
    EXPECT_THROW(run.run(), StageFailure);
  }
  {
    StageRun run(stage);
    run.set_packing(made_up_blend());
    run.param("shell_thickness") = 0.1;
    run.param("shell_count") = 61;
    EXPECT_THROW(run.run(), StageFailure);
  }
}

}  // namespace
}  // namespace ppipe::stages
