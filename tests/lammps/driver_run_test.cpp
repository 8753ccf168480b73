// The driver ppipe-lammps on a 200-particle bidisperse scene, started as the
// stages start it (lammps_stage_runner.h): compression reaches its exit
// rule in a jammed state, adhesion on that output sticks the zero-contact
// particles (under either neighbour-list style), a killed run continues
// from its checkpoint, an unstable timestep is physically invalid, and two
// MPI ranks work.
#include <gtest/gtest.h>
#include <unistd.h>
#include <sys/wait.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "stages/lammps/checkpoint_files.h"
#include "stages/lammps/child_process.h"
#include "stages/lammps/driver_outcome.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps/neighbor_skin_rule.h"
#include "stages/lammps/run_artifact.h"
#include "stages/lammps/timestep_schedule.h"
#include "stages/physics/adhesion_release.h"
#include "stages/physics/contact_mechanics.h"
#include "stages/stage.h"
#include "store/hdf5_artifact.h"
#include "tests/lammps/lammps_scene_support.h"
#include "tests/lammps/neighbor_style_param.h"
#include "tests/support/temp_dir.h"

namespace ppipe::lammps {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void quiet(const std::string&) {}

// One compression shared by the tests that need its output.
class CompressedScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenes::point_at_the_driver();
    dir_ = new testing::TempDir();
    const DataFileState scene = scenes::bidisperse_scene(200, 5, collection_upper_);
    write_lammps_data_file(dir_->path() / "start.data", scene, "driver test");
    const DriverControl control = scenes::compression_control(dir_->path(), collection_upper_);
    summary_ = new json(run_lammps_driver(control, 1, quiet));
  }
  static void TearDownTestSuite() {
    delete summary_;
    delete dir_;
  }

  static testing::TempDir* dir_;
  static json* summary_;
  static std::vector<double> collection_upper_;
};

testing::TempDir* CompressedScene::dir_ = nullptr;
json* CompressedScene::summary_ = nullptr;
std::vector<double> CompressedScene::collection_upper_;

TEST_F(CompressedScene, CompressionReachesItsExitRuleJammed) {
  const json& s = *summary_;
  const TimeSeriesRow last = time_series_row_from_json(s.at("final"));
  RecordProperty("steps", std::to_string(s.at("steps").get<long>()));
  RecordProperty("phi", std::to_string(last.packing_fraction));
  RecordProperty("Z_nr", std::to_string(last.nonrattler_coordination));
  EXPECT_LT(last.cundall, 1e-3);
  EXPECT_LT(last.pressure_ratio, 1e-4);
  EXPECT_LT(last.max_relative_overlap, 1e-2);
  // Frictionless spheres jam isostatic: Z_nr ~ 6 (Sec. 2.1.3, 4.1.1).
  EXPECT_NEAR(last.nonrattler_coordination, 6.0, 0.4);
  EXPECT_NEAR(s.at("nonrattler_coordination_pruned").get<double>(), 6.0, 0.5);
  EXPECT_GT(last.packing_fraction, 0.6);
  EXPECT_LT(last.packing_fraction, 0.7);
  // The barostat holds the pressure it is given (thesis: P = 1e-6).
  EXPECT_NEAR(last.pressure, 1e-6, 0.05e-6);
  EXPECT_NEAR(last.virial_pressure, last.pressure, 1e-3 * last.pressure);
  EXPECT_FALSE(s.at("resumed").get<bool>());
  // The rule is "cundall AND pressure_ratio": at the exit both hold, and
  // the criteria that fired are those of the two that became true at the
  // last check, so the bits are 1, 2 or 3 (cundall = 1, pressure_ratio =
  // 2), never 0, and the names say the same.
  const int bits = s.at("exit_criteria_bits").get<int>();
  EXPECT_TRUE(bits == 1 || bits == 2 || bits == 3) << bits;
  const std::string fired = bits == 1 ? "cundall" : bits == 2 ? "pressure_ratio"
                                                              : "cundall+pressure_ratio";
  EXPECT_EQ(s.at("exit_criteria").get<std::string>(), fired);
  EXPECT_EQ(s.at("satisfied_criteria").get<std::string>(), "cundall+pressure_ratio");

  // run.h5: a row every 5 000 steps from step 0, and the final contact list.
  store::Hdf5Reader run(dir_->path() / kRunFileName);
  const auto steps = run.read_doubles("timeseries/step");
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(s.at("steps").get<long>() / 5000 + 1));
  EXPECT_EQ(steps.front(), 0.0);
  EXPECT_EQ(run.shape("timeseries/box_H"), (std::vector<std::uint64_t>{steps.size(), 3, 3}));
  EXPECT_EQ(run.read_doubles("contacts/normal_force").size(),
            static_cast<std::size_t>(last.contacts));
  const RunFinalState final_state = read_run_final_state(dir_->path() / kRunFileName);
  EXPECT_EQ(final_state.size(), 200u);
  // H is upper triangular (LAMMPS's convention), and each of the three
  // tilts xy, xz, yz moved away from the cubic start: all six degrees of
  // freedom are free (a barostat coupling only x, y, z, or only some
  // tilts, leaves one at zero).
  const auto& h = final_state.box_h;
  EXPECT_EQ(h[3], 0.0);
  EXPECT_EQ(h[6], 0.0);
  EXPECT_EQ(h[7], 0.0);
  for (const double tilt : {h[1], h[2], h[5]}) EXPECT_GT(std::abs(tilt), 1e-6 * h[0]) << tilt;
  // The box volume det H = lx ly lz holds the solid volume at the reported
  // packing fraction: phi = sum(pi/6 d^3) / (lx ly lz).
  double solid = 0.0;
  for (const double d : final_state.diameters) solid += 3.14159265358979323846 / 6.0 * d * d * d;
  EXPECT_NEAR(solid / (h[0] * h[4] * h[8]), last.packing_fraction, 1e-6);
}

// The same adhesion, from the same start, once per neighbour-list style.
TEST_F(CompressedScene, AdhesionSticksTheZeroContactParticles) {
  const RunFinalState compressed = read_run_final_state(dir_->path() / kRunFileName);
  // The adhere stage's release (Sec. 3.1) with the thesis surface energy.
  std::size_t released = 0;
  {
    testing::TempDir probe;
    scenes::adhesion_control(probe.path(), compressed, collection_upper_, &released);
  }
  ASSERT_GT(released, 20u);
  const double before = static_cast<double>(std::count(compressed.contact_counts.begin(),
                                                       compressed.contact_counts.end(), 0)) /
                        200.0;
  RecordProperty("zero_contact_before", std::to_string(before));
  EXPECT_GT(before, 0.2);

  for (const NeighborStyle style : {NeighborStyle::Multi, NeighborStyle::Bin}) {
    const std::string name = neighbor_style_name(style);
    SCOPED_TRACE("neighbor " + name);
    testing::TempDir adhesion;
    DriverControl c = scenes::adhesion_control(adhesion.path(), compressed, collection_upper_);
    c.neighbor.style = style;
    const json s = run_lammps_driver(c, 1, quiet);
    const TimeSeriesRow last = time_series_row_from_json(s.at("final"));
    RecordProperty("zero_contact_after_" + name, std::to_string(last.zero_contact_fraction));
    RecordProperty("steps_" + name, std::to_string(s.at("steps").get<long>()));
    RecordProperty("atom_steps_per_second_" + name,
                   std::to_string(s.at("atom_steps_per_second").get<double>()));
    EXPECT_LT(last.zero_contact_fraction, 0.01);
    EXPECT_LT(last.max_relative_overlap, 3e-2);
    EXPECT_FALSE(s.at("exit_criteria").get<std::string>().empty());
    // The cell does not move without the barostat.
    for (int k = 0; k < 9; ++k) EXPECT_EQ(last.box_h[k], compressed.box_h[k]);
  }
}

TEST(DriverRun, KilledRunContinuesFromItsNewestCheckpoint) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  write_lammps_data_file(dir / "start.data", scenes::bidisperse_scene(200, 5, upper), "kill");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  control.checkpoint_interval = 20000;
  write_driver_control(dir / kControlFileName, control);

  {
    ChildOptions options;
    options.log_file = dir / kDriverLogFileName;
    options.drop_environment_prefixes = mpi_runtime_environment_prefixes();
    ChildProcess child(driver_command(find_lammps_driver(), dir / kControlFileName, 1), options);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!newest_checkpoint(dir.path(), control.run_identity) && !child.poll() &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    child.send_signal(SIGKILL);
    const ChildExit exit = child.wait(std::chrono::milliseconds(5), {});
    ASSERT_FALSE(exit.exited) << "the run ended before it could be killed";
  }
  const auto checkpoint = newest_checkpoint(dir.path(), control.run_identity);
  ASSERT_TRUE(checkpoint);
  ASSERT_FALSE(fs::exists(dir / kOutcomeFileName));

  const json s = run_lammps_driver(control, 1, quiet);
  EXPECT_TRUE(s.at("resumed").get<bool>());
  EXPECT_GE(s.at("resumed_from_step").get<long>(), checkpoint->step);
  EXPECT_EQ(s.at("attempts").get<int>(), 2);
  const TimeSeriesRow last = time_series_row_from_json(s.at("final"));
  EXPECT_LT(last.cundall, 1e-3);
  EXPECT_NEAR(last.nonrattler_coordination, 6.0, 0.5);
  // The time series runs on through the resume: one row per check from 0.
  store::Hdf5Reader run(dir / kRunFileName);
  const auto steps = run.read_doubles("timeseries/step");
  for (std::size_t k = 0; k < steps.size(); ++k) EXPECT_EQ(steps[k], 5000.0 * k);
}

TEST(DriverRun, TooLargeTimestepIsPhysicallyInvalid) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  write_lammps_data_file(dir / "start.data", scenes::bidisperse_scene(200, 5, upper), "unstable");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  // dt of several collision times instead of a tenth of one.
  control.timestep.initial_fraction = 0.2;
  control.timestep.fraction = 0.2;
  try {
    run_lammps_driver(control, 1, quiet);
    FAIL() << "an unstable run was reported as a result";
  } catch (const stages::StageFailure& failure) {
    RecordProperty("message", failure.what());
    EXPECT_TRUE(failure.physically_invalid()) << failure.what();
    // The kinetic-energy halt fires (fix halt, within the first chunk: at
    // step 180 of 5000 on this scene), before any check could see the
    // overlaps; the overlap or non-finite guards firing instead would mean
    // the halt no longer stops an exploding run early.
    const std::string message = failure.what();
    EXPECT_NE(message.find("simulation unstable at step"), std::string::npos) << message;
    EXPECT_NE(message.find("the kinetic energy reached"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(dir / kRunFileName));
}

// The collapse skin (neighbor_skin_rule.h) as the driver applies it: a
// cell driven in fast (P ten times the default, a thirtieth of the
// barostat's damping time; a 200-particle cell at the defaults is too
// small to move the skin) widens the skin above the base while it
// collapses; every chunk's skin is the rule applied to the two checks
// before it, and never above the cap. A checkpoint at every check, so that
// every row is in the last one (the run ends at its step limit).
TEST(DriverRun, CollapsingCellWidensTheNeighbourSkin) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  write_lammps_data_file(dir / "start.data", scenes::bidisperse_scene(200, 5, upper), "collapse");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  control.barostat.pressure = 1e-5;
  control.barostat.damping_time = 300;
  control.neighbor.max_skin = 3.0;
  control.check_interval = 1000;
  control.checkpoint_interval = 1000;
  control.timestep.update_interval = 1000;
  control.max_steps = 8000;
  try {
    run_lammps_driver(control, 1, quiet);
  } catch (const stages::StageFailure& failure) {
    EXPECT_TRUE(failure.physically_invalid()) << failure.what();
    RecordProperty("ended", failure.what());
  }
  const auto checkpoint = newest_checkpoint(dir.path(), control.run_identity);
  ASSERT_TRUE(checkpoint);
  const auto& rows = checkpoint->state.rows;
  ASSERT_GE(rows.size(), 4u);
  double widest = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double expected =
        k < 2 ? control.neighbor.skin
              : collapse_neighbor_skin(rows[k - 2].box_h, rows[k - 1].box_h,
                                       rows[k - 1].step - rows[k - 2].step, control.neighbor.skin,
                                       control.neighbor.max_skin);
    EXPECT_EQ(rows[k].neighbor_skin, expected) << "check " << k;
    widest = std::max(widest, rows[k].neighbor_skin);
  }
  EXPECT_GT(widest, control.neighbor.skin);
  EXPECT_LE(widest, control.neighbor.max_skin);
}

// The unsettled growth limit (timestep_schedule.h): the same fast collapse
// with dt updated at every check. Every update's growth is at most the
// limit that the cell volumes of the interval before it select, recomputed
// here from the stored boxes; and the cell swings enough that the smaller
// limit binds at least once, where 2 would have allowed more.
TEST(DriverRun, ASwingingCellSlowsTheTimestepsGrowth) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  write_lammps_data_file(dir / "start.data", scenes::bidisperse_scene(200, 5, upper), "swing");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  control.barostat.pressure = 1e-5;
  control.barostat.damping_time = 300;
  control.check_interval = 1000;
  control.checkpoint_interval = 1000;
  control.timestep.initial_steps = 1000;
  control.timestep.update_interval = 1000;
  control.timestep.unsettled_growth_per_update = std::pow(2.0, 0.2);
  control.timestep.settled_volume_change = 0.02;
  control.max_steps = 12000;
  try {
    run_lammps_driver(control, 1, quiet);
  } catch (const stages::StageFailure& failure) {
    EXPECT_TRUE(failure.physically_invalid()) << failure.what();
  }
  const auto checkpoint = newest_checkpoint(dir.path(), control.run_identity);
  ASSERT_TRUE(checkpoint);
  const auto& rows = checkpoint->state.rows;
  ASSERT_GE(rows.size(), 6u);
  const auto volume = [](const TimeSeriesRow& row) {
    return row.box_h[0] * row.box_h[4] * row.box_h[8];
  };
  int unsettled_binding = 0;
  for (std::size_t k = 2; k < rows.size(); ++k) {
    // The update at check k - 1 set the dt of the steps up to check k.
    const double range = relative_volume_range({volume(rows[k - 2]), volume(rows[k - 1])});
    const double limit = timestep_growth_limit(control.timestep, range);
    const double growth = rows[k].timestep / rows[k - 1].timestep;
    EXPECT_LE(growth, limit * (1.0 + 1e-12)) << "update at step " << rows[k - 1].step;
    if (limit < 2.0 && std::abs(growth - limit) < 1e-12 * limit) ++unsettled_binding;
  }
  EXPECT_GT(unsettled_binding, 0);
}

TEST(DriverRun, TwoMpiRanksRunTheSameStage) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  write_lammps_data_file(dir / "start.data", scenes::bidisperse_scene(200, 5, upper), "mpi");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  control.max_steps = 10000;  // two checks, then the step limit
  // Watched as the stages watch their worker: rank 0 checks, every rank
  // takes its answer (ranks that took different branches would hang).
  control.watch_pid = static_cast<int>(::getpid());
  try {
    run_lammps_driver(control, 2, quiet);
    FAIL() << "10 000 steps cannot reach the exit rule";
  } catch (const stages::StageFailure& failure) {
    EXPECT_TRUE(failure.physically_invalid()) << failure.what();
    // The step limit reached after a check, with the values of that check
    // (not "no exit within max_steps", which is the limit reached before
    // any chunk could run).
    const std::string what = failure.what();
    EXPECT_NE(what.find("exit criteria not reached within max_steps = 10000 (C = "),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find("no exit within max_steps"), std::string::npos) << what;
  }
  const auto outcome = read_driver_outcome(dir / kOutcomeFileName);
  ASSERT_TRUE(outcome);
  EXPECT_EQ(outcome->summary.at("mpi_ranks").get<int>(), 2);
  EXPECT_EQ(outcome->summary.at("atoms").get<int>(), 200);
  EXPECT_EQ(outcome->summary.at("steps").get<int>(), 10000);
}

// The watched worker is gone: both ranks stop after the first chunk,
// together, and the stage says why.
TEST(DriverRun, TwoMpiRanksStopTogetherWhenTheWorkerIsGone) {
  scenes::point_at_the_driver();
  testing::TempDir dir;
  std::vector<double> upper;
  write_lammps_data_file(dir / "start.data", scenes::bidisperse_scene(200, 5, upper), "mpi");
  DriverControl control = scenes::compression_control(dir.path(), upper);
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);  // reaped: the pid names no process now
  control.watch_pid = static_cast<int>(gone);
  try {
    run_lammps_driver(control, 2, quiet);
    FAIL() << "the driver ran on without its worker";
  } catch (const stages::StageFailure& failure) {
    EXPECT_FALSE(failure.physically_invalid()) << failure.what();
    EXPECT_NE(std::string(failure.what()).find("stage process was gone"), std::string::npos)
        << failure.what();
  }
}

}  // namespace
}  // namespace ppipe::lammps
