// The JKR force-overlap relation of the installed LAMMPS and of the
// project's ppipe/jkr against thesis Eqs. 2.11-2.12: sphere 2 approaches to
// an overlap of delta_c/2, then retracts past -delta_c, slowly and without
// damping (e = 1), while the force is sampled. The project's model runs
// under both neighbour-list styles.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "stages/lammps/contact_model_commands.h"
#include "stages/lammps/lammps_input.h"
#include "stages/lammps/two_sphere_scene.h"
#include "stages/physics/contact_mechanics.h"
#include "tests/lammps/neighbor_style_param.h"
#include "tests/support/temp_dir.h"

namespace ppipe::lammps {
namespace {

namespace physics = ppipe::physics;

constexpr double kGamma = 0.01;  // delta_c = 0.0405 for unit spheres, E* = 2.5
const physics::JkrContact kUnitSpheres{kGamma, 0.25, 2.5};
const ContactMaterial kElasticAdhesive{5.0, 0.0, 1.0, kGamma};

struct SweepResult {
  std::vector<ForceSample> approach, retract;
  double release_overlap = 0.0;  // last overlap with a non-zero force
  double most_tensile_force = 0.0;
};

SweepResult approach_and_retract(const std::string& pair_commands,
                                 NeighborStyle style = NeighborStyle::Multi) {
  TwoSphereSetup setup;
  setup.pair_commands = pair_commands;
  setup.neighbor_style = style;
  setup.timestep = 0.01;
  TwoSphereScene scene(setup);
  const double dc = physics::jkr_critical_overlap(kUnitSpheres);
  SweepResult result;
  // 1e-3 per time unit: quasi-static, 1e-5 of overlap per step.
  result.approach = scene.sweep(-0.5 * dc, 0.5 * dc, 1e-3, 100);
  result.retract = scene.sweep(0.5 * dc, -1.5 * dc, 1e-3, 2000);
  for (const auto& s : result.retract) {
    if (s.normal_force != 0.0) result.release_overlap = s.overlap;
    result.most_tensile_force = std::min(result.most_tensile_force, s.normal_force);
  }
  return result;
}

// Largest |F_lammps - F_jkr| / F_c over samples with overlap in [lo, hi],
// where the contact exists in the analytic model.
double worst_deviation(const std::vector<ForceSample>& samples, double lo, double hi) {
  double worst = 0.0;
  for (const auto& s : samples) {
    if (s.overlap < lo || s.overlap > hi) continue;
    const double expected = physics::jkr_normal_force(kUnitSpheres, s.overlap);
    worst = std::max(worst, std::abs(s.normal_force - expected));
  }
  return worst / physics::jkr_pull_off_force(kUnitSpheres);
}

TEST(InstalledJkr, NoForceBeforeTouchingThenTheJkrLoadingBranch) {
  const SweepResult r = approach_and_retract(installed_jkr_pair_commands(kElasticAdhesive));
  for (const auto& s : r.approach) {
    if (s.overlap < 0.0) {
      EXPECT_EQ(s.normal_force, 0.0) << s.overlap;
    }
  }
  // Its Eq. 2.9 leaves alpha(1) = 3e-4 of damping: 5e-6 F_c at this speed.
  EXPECT_LT(worst_deviation(r.approach, 0.0, 1.0), 1e-5);
}

// The defect: the installed JKR lets go at the overlap of the largest
// tension, a = a0/4^(1/3), delta = -0.4807 delta_c (F = -F_c), instead of
// tearing off at -delta_c (F = -5/9 F_c). Up to there it is exact.
TEST(InstalledJkr, ReleasesAtTheLargestTensionInsteadOfMinusDeltaC) {
  const SweepResult r = approach_and_retract(installed_jkr_pair_commands(kElasticAdhesive));
  const double dc = physics::jkr_critical_overlap(kUnitSpheres);
  const double fc = physics::jkr_pull_off_force(kUnitSpheres);
  RecordProperty("release_overlap_over_delta_c", std::to_string(r.release_overlap / dc));
  RecordProperty("most_tensile_force_over_F_c", std::to_string(r.most_tensile_force / fc));
  EXPECT_NEAR(r.release_overlap / dc, -0.4807, 2e-3);
  EXPECT_NEAR(r.most_tensile_force / fc, -1.0, 1e-4);
  EXPECT_LT(worst_deviation(r.retract, r.release_overlap, 1.0), 1e-5);
  // Between there and -delta_c the analytic contact still pulls with
  // 5/9 to 1 F_c; the installed one pulls with nothing.
  EXPECT_GT(worst_deviation(r.retract, -dc, r.release_overlap - 1e-4), 0.5);
}

class AdhesiveModel : public ::testing::TestWithParam<NeighborStyle> {};

TEST_P(AdhesiveModel, FollowsJkrOnApproachAndRetractionToMinusDeltaC) {
  const SweepResult r = approach_and_retract(adhesive_pair_commands(kElasticAdhesive), GetParam());
  const double dc = physics::jkr_critical_overlap(kUnitSpheres);
  const double fc = physics::jkr_pull_off_force(kUnitSpheres);
  for (const auto& s : r.approach) {
    if (s.overlap < 0.0) {
      EXPECT_EQ(s.normal_force, 0.0) << s.overlap;
    }
  }
  const double deviation =
      std::max(worst_deviation(r.approach, 0.0, 1.0), worst_deviation(r.retract, -dc, 1.0));
  RecordProperty("worst_deviation_over_F_c", std::to_string(deviation));
  RecordProperty("release_overlap_over_delta_c", std::to_string(r.release_overlap / dc));
  EXPECT_LT(deviation, 1e-9);
  // Samples are 1e-3 delta_c apart: the last attractive one lies within a
  // sample of -delta_c, with the tear-off force -5/9 F_c.
  EXPECT_NEAR(r.release_overlap / dc, -1.0, 2e-3);
  const auto last = std::find_if(r.retract.rbegin(), r.retract.rend(),
                                 [](const ForceSample& s) { return s.normal_force != 0.0; });
  EXPECT_NEAR(last->normal_force / fc, -5.0 / 9.0, 0.02);
  // Pull-off force: the most tensile force on the way is F_c = 3 pi gamma R*.
  EXPECT_NEAR(r.most_tensile_force / fc, -1.0, 1e-4);
  // The same landmarks in numbers known without the model's code:
  // F_c = 3 pi * 0.01 * 0.25 = 0.0235619, and the tear-off overlap
  // delta_c = 3/4 (pi^2 (2 gamma)^2 R* / E*^2)^(1/3)
  //         = 0.75 * (pi^2 * 4e-4 * 0.25 / 6.25)^(1/3) = 0.0405385.
  EXPECT_NEAR(r.most_tensile_force, -0.0235619449019, 1e-4 * 0.0235619449019);
  EXPECT_NEAR(r.release_overlap, -0.0405385153510, 2e-3 * 0.0405385153510);
}

TEST_P(AdhesiveModel, UnlikeSpheresUseTheirEffectiveRadius) {
  TwoSphereSetup setup;
  setup.neighbor_style = GetParam();
  setup.diameter_2 = 4.0;
  setup.two_types = true;
  setup.pair_commands = adhesive_pair_commands(kElasticAdhesive);
  TwoSphereScene scene(setup);
  const physics::JkrContact contact{kGamma, physics::effective_radius(0.5, 2.0), 2.5};
  for (double overlap : {0.05, 0.01, 0.0}) {
    const double expected = physics::jkr_normal_force(contact, overlap);
    EXPECT_NEAR(scene.static_normal_force(overlap), expected, 1e-9 * std::abs(expected)) << overlap;
  }
  // At zero overlap JKR pulls with 8/9 of the pull-off force
  // F_c = 3 pi gamma R* (surface energy gamma per surface, work of
  // adhesion 2 gamma): R* = 0.5 * 2 / 2.5 = 0.4, so
  // F(0) = -8/9 * 3 pi * 0.01 * 0.4 = -0.0335103. Guards the effective
  // radius of an unlike pair (R* = 0.25 or 1 gives -0.0209 or -0.0838).
  EXPECT_NEAR(scene.static_normal_force(0.0), -0.033510321638291, 1e-10);
}

// The contact memory survives a checkpoint: two spheres brought into
// contact and pulled back to -delta_c / 2 attract (the tensile branch); a
// fresh instance read from the restart file written there, with the pair
// style set again as a resume does, must give the same force. Without the
// memory the pair would be apart (force 0) until it touched again.
TEST_P(AdhesiveModel, TensileContactsSurviveARestart) {
  testing::TempDir dir;
  const std::filesystem::path restart = dir / "bonded.restart";
  const double dc = physics::jkr_critical_overlap(kUnitSpheres);
  double before = 0.0;
  {
    TwoSphereSetup setup;
    setup.neighbor_style = GetParam();
    setup.pair_commands = adhesive_pair_commands(kElasticAdhesive);
    setup.timestep = 0.01;
    TwoSphereScene scene(setup);
    scene.sweep(-0.5 * dc, 0.5 * dc, 1e-3, 50);
    const std::vector<ForceSample> retract = scene.sweep(0.5 * dc, -0.5 * dc, 1e-3, 50);
    before = retract.back().normal_force;
    scene.session().command("write_restart " + restart.string());
  }
  ASSERT_LT(before, -0.5 * physics::jkr_pull_off_force(kUnitSpheres));  // held in tension

  NeighborSettings neighbor;
  neighbor.skin = 0.3;
  neighbor.collection_upper_diameters = {1.0};
  neighbor.style = GetParam();
  LammpsSession resumed;
  resumed.commands(resume_setup_commands(restart));
  resumed.commands(adhesive_pair_commands(kElasticAdhesive) + neighbor_commands(neighbor) +
                   "timestep 0.01\nthermo 0\nrun 0\n");
  const double after = 0.5 * (resumed.force(2)[0] - resumed.force(1)[0]);
  EXPECT_NEAR(after, before, 1e-9 * std::abs(before));
}

INSTANTIATE_TEST_SUITE_P(NeighborStyles, AdhesiveModel, both_neighbor_styles(),
                         neighbor_style_test_name);

}  // namespace
}  // namespace ppipe::lammps
