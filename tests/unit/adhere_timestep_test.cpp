// The adhere stage hands the driver a timestep rule that resolves the JKR
// contacts it switches on (docs/stability.md, "What the stress suite found",
// 3): even when compress left every particle touching, so that nothing is
// released and the packing's own overlaps are tiny, dt must resolve the
// equilibrium overlap of Eq. A.1. The stage runs here against a fake driver
// that keeps the control file it was given.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include "stages/adhere_stage.h"
#include "stages/lammps/driver_control.h"
#include "stages/lammps/run_artifact.h"
#include "stages/particle_artifact.h"
#include "stages/stage.h"
#include "tests/support/temp_dir.h"

namespace ppipe::stages {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json adhesion_defaults(const Stage& stage) {
  json section = json::object();
  for (const auto& p : stage.spec().params) section[p.name] = p.default_value;
  return {{stage.spec().section, section}};
}

// A compress output of `n` spheres in a row along x, each touching its
// neighbours with overlap `overlap` (relative to the radius 1/2), at rest:
// every particle has a contact, so the release moves none.
void write_touching_row(const fs::path& dir, int n, double overlap) {
  const double spacing = 1.0 - overlap * 0.5;
  ParticleState packed;
  lammps::GatheredAtoms atoms;
  lammps::PackingAnalysis analysis;
  for (int i = 0; i < n; ++i) {
    packed.positions.push_back({0.5 + spacing * i, 2.0, 2.0});
    packed.diameters.push_back(1.0);
    packed.components.push_back(0);
    atoms.positions.push_back({0.5 + spacing * i, 2.0, 2.0});
    atoms.images.push_back({0, 0, 0});
    atoms.velocities.push_back({0.0, 0.0, 0.0});
    atoms.diameters.push_back(1.0);
    analysis.contact_counts.push_back(i == 0 || i == n - 1 ? 1 : 2);
  }
  const double edge = spacing * n;
  packed.component_names = {"mono"};
  packed.box_h = {edge, 0, 0, 0, 4, 0, 0, 0, 4};
  packed.collection_upper_diameters = {1.0};  // one collection: the largest diameter
  analysis.max_relative_overlap = overlap;
  fs::create_directories(dir);
  write_particle_state(dir / kParticleFileName, {"compress", 3, "c"}, packed);
  lammps::write_run_file(dir / lammps::kRunFileName, {"compress", 3, "c"}, "compress",
                         geometry::PeriodicCell({0, 0, 0}, {edge, 4, 4, 0, 0, 0}), atoms,
                         analysis, {});
}

TEST(AdhereTimestep, ResolvesTheEquilibriumOverlapWhenNothingIsReleased) {
  testing::TempDir dir;
  // The driver: keep the control file, then fail (the stage's failure is
  // expected; only what it asked for matters here).
  const fs::path kept = dir / "control-seen.json";
  const fs::path script = dir / "fake-ppipe-lammps";
  std::ofstream(script) << "#!/bin/sh\ncp control.json '" << kept.string() << "'\nexit 1\n";
  ::chmod(script.c_str(), 0755);
  ::setenv("PPIPE_LAMMPS_DRIVER", script.c_str(), 1);

  write_touching_row(dir / "compress", 12, 8.2e-5);  // random recipe 22's overlap
  const AdhereStage stage;
  StageContext context;
  context.params = adhesion_defaults(stage);
  context.inputs["compress"] = dir / "compress";
  context.output_dir = dir / "out";
  context.checkpoint_dir = dir / "checkpoints";
  context.identity = {"adhere", stage.spec().version, "test-key"};
  context.seed = 1;
  fs::create_directories(context.output_dir);
  EXPECT_THROW(stage.run(context), StageFailure);
  ::unsetenv("PPIPE_LAMMPS_DRIVER");

  ASSERT_TRUE(fs::exists(kept));
  const lammps::DriverControl control = lammps::read_driver_control(kept);
  // Defaults: eps = 1e-2 with the E* of Eq. A.1, so delta_e / r = eps
  // exactly (tests/unit/compress_stage_test.cpp, by hand); the packing's
  // own 8.2e-5 would have set a dt about 1/0.30 times too long.
  EXPECT_TRUE(control.timestep.resolve_contact_stiffness);
  EXPECT_NEAR(control.timestep.min_resolved_relative_overlap, 1e-2, 1e-12);
  // One timestep for the stage (Sec. 3.1), as before.
  EXPECT_EQ(control.timestep.update_interval, 0);
}

}  // namespace
}  // namespace ppipe::stages
