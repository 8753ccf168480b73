// Stage `lmpm` on a sample.h5 written by hand: its classes (component means,
// equal-volume and equal-count bins) worked out by hand, and its packing fractions
// equal to the LMPM library's for those classes.
#include "stages/lmpm_stage.h"

#include <gtest/gtest.h>

#include "stages/physics/lmpm.h"
#include "tests/unit/analysis_stage_support.h"
#include "tests/unit/group_stage_support.h"

namespace ppipe::stages {
namespace {

using testing::scalar;
using testing::StageRun;

double library_phi(const std::vector<double>& d, const std::vector<double>& x, double n0,
                   physics::UnmixedVolume unmixed = physics::UnmixedVolume::OwnClass) {
  physics::LmpmOptions options;
  options.unmixed_volume = unmixed;
  return physics::lmpm_packing_fraction(d, x, n0, options).packing_fraction;
}

// Component 0: 10 and 12 um (mean 11, d^3 sum 2728); component 1: 3, 4
// and 2.5 um (mean 19/6, d^3 sum 106.625); total 2834.625.
void prepare(StageRun& run) {
  testing::write_sample(run.input("sample"), {10, 12, 3, 4, 2.5}, {0, 0, 1, 1, 1},
                        {"coarse", "fine"});
}
constexpr double kTotal = 2834.625;

TEST(LmpmStage, ComponentMeansAndTwoBinsByHand) {
  const LmpmStage stage;
  StageRun run(stage);
  prepare(run);
  run.param("bins") = 2;
  run.param("bin_rule") = "equal_count";
  run.param("bin_diameter") = "arithmetic_mean";
  const StageResult result = run.run();
  EXPECT_NEAR(scalar(result, "phi_lmpm_components"),
              library_phi({11.0, 19.0 / 6.0}, {2728 / kTotal, 106.625 / kTotal}, 0.361), 1e-14);
  // Sorted 2.5, 3 | 4, 10, 12: means 2.75 and 26/3, d^3 sums 42.625 and 2792.
  EXPECT_NEAR(scalar(result, "phi_lmpm_bins"),
              library_phi({2.75, 26.0 / 3.0}, {42.625 / kTotal, 2792 / kTotal}, 0.361), 1e-14);
  // The same two numbers from tests/data/lmpm_reference.py (cases
  // stage_sample_components and stage_sample_two_bins), which does not go
  // through the library: guards the stage's classes and fractions even if
  // the library and the stage were wrong together.
  EXPECT_NEAR(scalar(result, "phi_lmpm_components"), 0.655920191778, 1e-11);
  EXPECT_NEAR(scalar(result, "phi_lmpm_bins"), 0.645189895874, 1e-11);
  EXPECT_EQ(scalar(result, "bins"), 2);
  EXPECT_EQ(scalar(result, "n0"), 0.361);
  // 19/6 / 11 = 0.29 >= r_c: both classes form one mixture, and on the tie
  // the coarsest class is reported.
  EXPECT_EQ(scalar(result, "controlling_component"), 0);
  EXPECT_NEAR(testing::component_scalar(result, 0, "lmpm_diameter_um"), 11.0, 1e-14);
  EXPECT_NEAR(testing::component_scalar(result, 1, "lmpm_volume_fraction"), 106.625 / kTotal,
              1e-15);

  const LmpmClassesArtifact classes = read_lmpm_classes(run.output(kLmpmFileName));
  EXPECT_NEAR(classes.bins.diameters[1], 26.0 / 3.0, 1e-14);
  EXPECT_EQ(classes.bins.particle_counts, (std::vector<std::size_t>{2, 3}));
  EXPECT_NEAR(classes.components.volume_fractions[0], 2728 / kTotal, 1e-15);
  EXPECT_EQ(classes.initial_porosity, 0.361);
  EXPECT_EQ(classes.options.unmixed_volume, physics::UnmixedVolume::OwnClass);
}

// The default bins: equal solid volume (two shares of 1417.3 of d^3), D[4,3].
// Sorted 2.5, 3, 4, 10 (d^3 sum 1106.625) | 12 (1728): adding 12 um to the
// first bin would overshoot its share by more than the bin falls short.
// D[4,3] of the first bin 10376.0625 / 1106.625 = 9.376; 9.376 / 12 = 0.78
// is above the interaction cut-off 0.741, so the two mix ideally and phi is
// 1 - n0 (tests/data/lmpm_reference.py, case stage_sample_two_volume_bins).
TEST(LmpmStage, DefaultBinsHoldEqualVolumesByHand) {
  const LmpmStage stage;
  StageRun run(stage);
  prepare(run);
  run.param("bins") = 2;
  const StageResult result = run.run();
  EXPECT_NEAR(scalar(result, "phi_lmpm_bins"), 0.639, 1e-12);
  const LmpmClassesArtifact classes = read_lmpm_classes(run.output(kLmpmFileName));
  EXPECT_EQ(classes.bins.particle_counts, (std::vector<std::size_t>{4, 1}));
  EXPECT_NEAR(classes.bins.diameters[0], 10376.0625 / 1106.625, 1e-13);
  EXPECT_NEAR(classes.bins.volume_fractions[1], 1728 / kTotal, 1e-15);
}

TEST(LmpmStage, NoMoreBinsThanParticles) {
  const LmpmStage stage;
  StageRun run(stage);
  prepare(run);  // default 200 bins for 5 particles: one bin each
  run.param("bin_rule") = "equal_count";
  const StageResult result = run.run();
  EXPECT_EQ(scalar(result, "bins"), 5);
  const std::vector<double> d = {2.5, 3, 4, 10, 12};
  std::vector<double> x;
  for (double v : d) x.push_back(v * v * v / kTotal);
  EXPECT_NEAR(scalar(result, "phi_lmpm_bins"), library_phi(d, x, 0.361), 1e-14);
}

TEST(LmpmStage, ModelChoicesReachTheModel) {
  // A coarse interacting pair (10, 5) with fines outside its mixture (0.5):
  // there the two unmixed-volume readings differ.
  const LmpmStage stage;
  StageRun run(stage);
  // One particle of 10 um, one of 5 um and 400 of 0.5 um (solid 50 of 1175).
  std::vector<double> diameters = {10, 5};
  std::vector<std::int32_t> components = {0, 1};
  for (int i = 0; i < 400; ++i) {
    diameters.push_back(0.5);
    components.push_back(2);
  }
  testing::write_sample(run.input("sample"), diameters, components, {"a", "b", "c"});
  run.param("unmixed_volume") = "controlling_mixture";
  run.param("n0") = 0.4;
  const StageResult result = run.run();
  const std::vector<double> d = {10, 5, 0.5};
  const std::vector<double> x = {1000 / 1175.0, 125 / 1175.0, 50 / 1175.0};
  const double scripts = library_phi(d, x, 0.4, physics::UnmixedVolume::ControllingMixture);
  EXPECT_NEAR(scalar(result, "phi_lmpm_components"), scripts, 1e-14);
  EXPECT_GT(std::abs(scripts - library_phi(d, x, 0.4)), 1e-7);
  EXPECT_EQ(read_lmpm_classes(run.output(kLmpmFileName)).options.unmixed_volume,
            physics::UnmixedVolume::ControllingMixture);
}

TEST(LmpmStage, AnEmptySampleFails) {
  const LmpmStage stage;
  StageRun run(stage);
  store::Hdf5Writer out(run.input("sample") / kSampleFileName, {"sample", 1, "k"});
  out.write("diameters_um", std::vector<double>{}, {0});
  out.write("components", std::vector<std::int32_t>{}, {0});
  out.write("component_names", std::vector<std::string>{"a"});
  out.close();
  EXPECT_THROW(run.run(), StageFailure);
}

}  // namespace
}  // namespace ppipe::stages
