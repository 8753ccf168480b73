// The files between a LAMMPS stage and its driver: the control file, the
// checkpoints, the outcome and the reading of LAMMPS's error lines.
#include <gtest/gtest.h>

#include <fstream>

#include "stages/lammps/checkpoint_files.h"
#include "stages/lammps/driver_control.h"
#include "stages/lammps/driver_outcome.h"
#include "tests/support/temp_dir.h"

namespace ppipe::lammps {
namespace {

namespace fs = std::filesystem;

DriverControl sample_control() {
  DriverControl c;
  c.phase = "compress";
  c.run_identity = "abc";
  c.artifact_stage = "compress";
  c.artifact_stage_version = 1;
  c.start_data = "/tmp/start.data";
  c.run_dir = "/tmp/run";
  c.atom_types = 2;
  c.barostat.enabled = true;
  c.neighbor.collection_upper_diameters = {1.5, 3.25};
  c.exit = {{{Criterion::Cundall, 0.01}, {Criterion::PressureRatio, 1e-3}}, Combination::All};
  return c;
}

TEST(DriverControl, RoundTripThroughJson) {
  const DriverControl c = sample_control();
  const DriverControl back = driver_control_from_json(to_json(c));
  EXPECT_EQ(to_json(back), to_json(c));
  EXPECT_EQ(back.neighbor.collection_upper_diameters[1], 3.25);
  EXPECT_EQ(back.neighbor.style, NeighborStyle::Multi);
  DriverControl binned = c;
  binned.neighbor.style = NeighborStyle::Bin;
  EXPECT_EQ(driver_control_from_json(to_json(binned)).neighbor.style, NeighborStyle::Bin);
  EXPECT_EQ(back.timestep.initial_steps, 100000);
  EXPECT_TRUE(back.barostat.enabled);
}

TEST(DriverControl, RejectsIntervalsThatAreNotMultiplesOfTheCheckInterval) {
  nlohmann::json j = to_json(sample_control());
  j["checkpoint_interval"] = 30000;
  EXPECT_THROW(driver_control_from_json(j), std::runtime_error);
  j = to_json(sample_control());
  j["timestep"]["initial_steps"] = 10000;
  EXPECT_THROW(driver_control_from_json(j), std::runtime_error);
  j = to_json(sample_control());
  j["format"] = 99;
  EXPECT_THROW(driver_control_from_json(j), std::runtime_error);
  j = to_json(sample_control());
  j.erase("neighbor");
  EXPECT_THROW(driver_control_from_json(j), std::runtime_error);
  j = to_json(sample_control());
  j["neighbor"]["style"] = "nsq";
  EXPECT_THROW(driver_control_from_json(j), std::runtime_error);
}

DriverState state_at(std::int64_t step) {
  DriverState s;
  s.step = step;
  s.timestep = 0.25;
  TimeSeriesRow row;
  row.step = step;
  row.cundall = std::numeric_limits<double>::infinity();  // travels as "inf"
  s.rows.push_back(row);
  s.satisfied = {Criterion::PressureRatio};
  return s;
}

void fake_restart(const fs::path& dir, std::int64_t step, const std::string& bytes = "restart") {
  std::ofstream(checkpoint_restart_staging_path(dir, step)) << bytes;
}

TEST(Checkpoints, NewestCompleteOneIsFoundAndOlderOnesPruned) {
  testing::TempDir dir;
  EXPECT_FALSE(newest_checkpoint(dir.path(), "abc"));
  for (std::int64_t step : {1000, 2000, 3000}) {
    fake_restart(dir.path(), step);
    commit_checkpoint(dir.path(), "abc", step, state_at(step));
  }
  const auto newest = newest_checkpoint(dir.path(), "abc");
  ASSERT_TRUE(newest);
  EXPECT_EQ(newest->step, 3000);
  EXPECT_EQ(newest->state.timestep, 0.25);
  EXPECT_TRUE(std::isinf(newest->state.rows.at(0).cundall));
  EXPECT_EQ(newest->state.satisfied.at(0), Criterion::PressureRatio);
  EXPECT_FALSE(fs::exists(checkpoint_restart_path(dir.path(), 1000)));  // two kept
  EXPECT_TRUE(fs::exists(checkpoint_restart_path(dir.path(), 2000)));
  EXPECT_FALSE(newest_checkpoint(dir.path(), "another key"));
}

TEST(Checkpoints, IncompleteOrDamagedOnesAreIgnored) {
  testing::TempDir dir;
  fake_restart(dir.path(), 1000);
  commit_checkpoint(dir.path(), "abc", 1000, state_at(1000));
  // Killed while LAMMPS wrote the restart: no .json.
  fake_restart(dir.path(), 2000);
  // A restart cut short after its .json was written (commit prunes the
  // incomplete 2000 on the way, so it is made again).
  fake_restart(dir.path(), 3000, "restart file");
  commit_checkpoint(dir.path(), "abc", 3000, state_at(3000));
  EXPECT_FALSE(fs::exists(checkpoint_restart_staging_path(dir.path(), 2000)));
  EXPECT_TRUE(fs::exists(checkpoint_restart_path(dir.path(), 1000)));
  fake_restart(dir.path(), 2000);
  std::ofstream(checkpoint_restart_path(dir.path(), 3000), std::ios::trunc) << "re";
  const auto newest = newest_checkpoint(dir.path(), "abc");
  ASSERT_TRUE(newest);
  EXPECT_EQ(newest->step, 1000);
  remove_checkpoints_after(dir.path(), 1000);
  EXPECT_FALSE(fs::exists(checkpoint_restart_staging_path(dir.path(), 2000)));
  EXPECT_FALSE(fs::exists(checkpoint_restart_path(dir.path(), 3000)));
  EXPECT_TRUE(fs::exists(checkpoint_restart_path(dir.path(), 1000)));
  remove_checkpoints(dir.path());
  EXPECT_FALSE(newest_checkpoint(dir.path(), "abc"));
}

TEST(DriverOutcome, RoundTripAndMissingFile) {
  testing::TempDir dir;
  DriverOutcome outcome;
  outcome.status = DriverStatus::PhysicallyInvalid;
  outcome.reason = "lost atoms at step 5";
  outcome.summary = {{"steps", 5}};
  write_driver_outcome(dir / "outcome.json", outcome);
  const auto back = read_driver_outcome(dir / "outcome.json");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->status, DriverStatus::PhysicallyInvalid);
  EXPECT_EQ(back->reason, outcome.reason);
  EXPECT_EQ(back->summary.at("steps"), 5);
  EXPECT_FALSE(read_driver_outcome(dir / "missing.json"));
  std::ofstream(dir / "broken.json") << "{\"status\":";
  EXPECT_FALSE(read_driver_outcome(dir / "broken.json"));
}

TEST(LammpsErrors, LastErrorLineIsFoundAndClassified) {
  testing::TempDir dir;
  std::ofstream(dir / "log") << "LAMMPS (29 Sep 2021 - Update 2)\n"
                                "WARNING: Proc sub-domain size < neighbor skin (src/domain.cpp:1)\n"
                                "ERROR: Unknown command: foo (src/input.cpp:232)\n"
                                "Last command: foo\n";
  EXPECT_EQ(last_lammps_error(dir / "log"), "ERROR: Unknown command: foo (src/input.cpp:232)");
  std::ofstream(dir / "mpi") << "ERROR on proc 1: Non-numeric atom coords - simulation unstable "
                                "(src/domain.cpp:538)\n";
  const std::string unstable = last_lammps_error(dir / "mpi");
  EXPECT_EQ(unstable.rfind("ERROR on proc 1:", 0), 0u);
  EXPECT_TRUE(is_instability_error(unstable));
  EXPECT_FALSE(is_instability_error("ERROR: Unknown command: foo (src/input.cpp:232)"));
  EXPECT_TRUE(is_instability_error("ERROR: Lost atoms: original 200 current 199"));
  EXPECT_TRUE(is_instability_error("ERROR: Triclinic box skew is too large (src/domain.cpp:1)"));
  EXPECT_TRUE(is_instability_error(
      "ERROR: Fix npt/nph has tilted box too far in one step - periodic cell is too far from "
      "equilibrium state (src/fix_nh.cpp:1245)"));
  EXPECT_EQ(last_lammps_error(dir / "no such log"), "");
  // From the start of the current attempt on: the earlier error is not seen.
  const std::string earlier = "ERROR: Lost atoms: original 200 current 199\n";
  std::ofstream(dir / "two attempts") << earlier << "ppipe: attempt started ...\nstep 5000\n";
  EXPECT_EQ(last_lammps_error(dir / "two attempts"), "ERROR: Lost atoms: original 200 current 199");
  EXPECT_EQ(last_lammps_error(dir / "two attempts", earlier.size()), "");
}

}  // namespace
}  // namespace ppipe::lammps
