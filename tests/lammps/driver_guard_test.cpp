// The driver's guards through its real loop (stages/lammps/driver_loop.cpp),
// each on a scene built to trip exactly one of them: an unstable start
// (step 0), a packing whose overlaps exceed the result's limit when the exit
// rule holds, atoms lost from the cell, a kinetic-energy halt that fires on
// the last step of a chunk (so the run completes the chunk and the loop's
// own check must catch it), and the cell-growth limit of a resumed run,
// which must stay twice the volume the stage started in, not twice the
// checkpoint's.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stages/lammps/checkpoint_files.h"
#include "stages/lammps/driver_outcome.h"
#include "stages/lammps/lammps_input.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps/run_artifact.h"
#include "stages/stage.h"
#include "tests/lammps/lammps_scene_support.h"
#include "tests/support/temp_dir.h"

namespace ppipe::lammps {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void quiet(const std::string&) {}

// A simple cubic lattice of `per_edge`^3 equal spheres of diameter
// `diameter` at spacing 1 in a periodic cube: each sphere overlaps its six
// neighbours by diameter - 1, a relative overlap (over the radius) of
// 2 (diameter - 1) / diameter, and the forces on every sphere cancel.
DataFileState overlapping_lattice(int per_edge, double diameter) {
  DataFileState s;
  for (int i = 0; i < per_edge; ++i) {
    for (int j = 0; j < per_edge; ++j) {
      for (int k = 0; k < per_edge; ++k) {
        s.positions.push_back({i + 0.5, j + 0.5, k + 0.5});
        s.diameters.push_back(diameter);
        s.types.push_back(1);
      }
    }
  }
  const double edge = per_edge;
  s.box_h = {edge, 0, 0, 0, edge, 0, 0, 0, edge};
  s.atom_types = 1;
  return s;
}

// A fixed cell (no barostat) and an exit rule that holds at the first
// check, so the run ends there.
DriverControl lattice_control(const fs::path& dir, double diameter) {
  DriverControl c = scenes::compression_control(dir, {diameter});
  c.run_identity = "test-lattice";
  c.atom_types = 1;
  c.barostat.enabled = false;
  c.timestep.initial_steps = 0;
  c.timestep.update_interval = 0;
  c.exit = {{{Criterion::Cundall, 1.0}}, Combination::Any};
  return c;
}

// The failure's message, and the outcome file's status: physically
// invalid, with no run.h5 written.
std::string physically_invalid_message(const DriverControl& control) {
  try {
    run_lammps_driver(control, 1, quiet);
  } catch (const stages::StageFailure& failure) {
    EXPECT_TRUE(failure.physically_invalid()) << failure.what();
    EXPECT_FALSE(fs::exists(control.run_dir / kRunFileName));
    const auto outcome = read_driver_outcome(control.run_dir / kOutcomeFileName);
    EXPECT_TRUE(outcome && outcome->status == DriverStatus::PhysicallyInvalid);
    return failure.what();
  }
  ADD_FAILURE() << "the run was reported as a result";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Relative overlap 2 (1.3 - 1) / 1.3 = 0.4615 > the limit 0.1: caught on
// the start state, before a single step.
TEST(DriverGuard, UnstableStartIsCaughtAtStepZero) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  write_lammps_data_file(dir / "start.data", overlapping_lattice(5, 1.3), "unstable start");
  const DriverControl control = lattice_control(dir.path(), 1.3);
  const std::string message = physically_invalid_message(control);
  EXPECT_TRUE(contains(message, "simulation unstable: largest relative overlap 0.4615 above 0.1 "
                                "at step 0"))
      << message;
  const auto outcome = read_driver_outcome(dir / kOutcomeFileName);
  ASSERT_TRUE(outcome);
  EXPECT_EQ(outcome->summary.at("steps").get<long>(), 0);
}

// Relative overlap 2 (1.002 - 1) / 1.002 = 0.003992: below the instability
// limit, above a result limit of 1e-3. The exit rule holds at the first
// check (step 5000); the overlap guard must then refuse the result.
TEST(DriverGuard, OverlapAboveTheLimitWhenTheExitRuleHoldsIsInvalid) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  write_lammps_data_file(dir / "start.data", overlapping_lattice(5, 1.002), "overlapping");
  DriverControl control = lattice_control(dir.path(), 1.002);
  control.max_relative_overlap = 1e-3;
  const std::string message = physically_invalid_message(control);
  EXPECT_TRUE(contains(message, "the exit rule held at step 5000, but the largest relative "
                                "overlap 0.003992 exceeds the limit 0.001"))
      << message;

  // The same packing under a limit above its overlap is a result.
  testing::TempDir accepted;
  write_lammps_data_file(accepted / "start.data", overlapping_lattice(5, 1.002), "overlapping");
  DriverControl loose = lattice_control(accepted.path(), 1.002);
  loose.max_relative_overlap = 1e-2;
  const json s = run_lammps_driver(loose, 1, quiet);
  EXPECT_EQ(s.at("steps").get<long>(), 5000);
  EXPECT_NEAR(time_series_row_from_json(s.at("final")).max_relative_overlap, 0.003992, 1e-5);
}

// One sphere moves many cell lengths per step: LAMMPS remaps an atom by one
// period at a time, so on one rank it leaves the cell and is dropped
// (`thermo_modify lost warn`). The chunk still completes; the count at the
// check must catch it.
TEST(DriverGuard, LostAtomsAreCaughtAtTheCheck) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  DataFileState scene = scenes::bidisperse_scene(200, 5, upper);
  scene.velocities.assign(scene.size(), {0.0, 0.0, 0.0});
  scene.velocities[0] = {1e9, 0.0, 0.0};
  write_lammps_data_file(dir / "start.data", scene, "lost atom");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  control.barostat.enabled = false;
  const std::string message = physically_invalid_message(control);
  // The count at the check, not the halt's reason (no halt fires: the
  // lost atom takes its kinetic energy with it).
  EXPECT_TRUE(contains(message, "lost atoms at step 5000: 199 of 200 left")) << message;
}

// A halt that fires on the last step of a chunk leaves LAMMPS's run
// complete (done == chunk). Chunks of one step (a check every step) make
// every halt such a halt; the cell, under tension (P < 0) from the
// placement, grows until the cell-growth limit (twice the start volume)
// stops it, and the run must end there, physically invalid, with that
// reason (not run on to max_steps, nor be judged by the exit rule). The
// loop's check of the halt limits after a chunk reports it at the step it
// fired; without that check the halt fires again at once in the next
// chunk, which then reports the same (measured: removing the check leaves
// this test passing), so the check is a second line, not the only one.
TEST(DriverGuard, HaltOnTheLastStepOfAChunkIsCaughtByTheLoop) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  write_lammps_data_file(dir / "start.data", scenes::bidisperse_scene(200, 5, upper), "tension");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  control.barostat.pressure = -1e-3;
  control.check_interval = 1;
  control.max_steps = 20000;
  const std::string message = physically_invalid_message(control);
  EXPECT_TRUE(contains(message, "simulation unstable at step ")) << message;
  EXPECT_TRUE(contains(message, "the cell grew to 2 times its start volume")) << message;
}

// A compression stopped by max_steps after its checkpoint at step 40 000 is
// continued from that checkpoint under tension (P < 0), so that its cell
// grows without bound. The growth limit is twice the start cell's volume,
// read back from the time series' first row: the message names that
// volume, the placement's cube, not the (smaller) checkpoint's cell.
TEST(DriverGuard, ResumedRunKeepsTheStartVolumeAsItsGrowthBaseline) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  const DataFileState scene = scenes::bidisperse_scene(200, 5, upper);
  write_lammps_data_file(dir / "start.data", scene, "resume baseline");
  const double start_volume = scene.box_h[0] * scene.box_h[4] * scene.box_h[8];

  // The cell first swells a little under the barostat's start, then
  // shrinks: the checkpoint of step 40 000 is well inside the start cell.
  DriverControl first = scenes::compression_control(dir.path(), upper);
  first.checkpoint_interval = 20000;
  first.max_steps = 60000;
  EXPECT_TRUE(contains(physically_invalid_message(first), "max_steps = 60000"));
  const auto checkpoint = newest_checkpoint(dir.path(), first.run_identity);
  ASSERT_TRUE(checkpoint);
  ASSERT_EQ(checkpoint->step, 40000);
  const auto& h = checkpoint->state.rows.back().box_h;
  const double checkpoint_volume = h[0] * h[4] * h[8];
  ASSERT_LT(checkpoint_volume, 0.9 * start_volume)
      << "the cell did not shrink before the checkpoint";

  DriverControl resumed = first;
  resumed.max_steps = 600000;
  resumed.barostat.pressure = -1e-3;
  const std::string message = physically_invalid_message(resumed);
  EXPECT_TRUE(contains(message, "the cell grew to 2 times its start volume")) << message;
  EXPECT_TRUE(contains(message, fmt::format("start volume {:.6g}", start_volume))) << message;
}

}  // namespace
}  // namespace ppipe::lammps
