// Same key, same bytes: a LAMMPS stage killed anywhere and resumed from its
// newest checkpoint ends with exactly the packing of the run that was never
// interrupted (every run passes through its own checkpoints,
// driver_loop.cpp). The 200-particle scene of driver_run_test is compressed
// (unstaged and staged) and then adhered once without interruption, and
// each again with the driver killed at three different points; every
// time-series value, every particle's position, velocity, image and contact
// count, the contact list and the cell are compared bit for bit.
//
// Guards against: a resume that re-reads the restart file while an
// uninterrupted run does not (the quickstart's scene 1 ended at phi 0.7084
// uninterrupted and 0.6897 resumed from step 40 000 before), and a
// continuation that carries the driver's own state (the timestep, the
// previous check's values) other than through the checkpoint file.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <functional>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "stages/lammps/checkpoint_files.h"
#include "stages/lammps/child_process.h"
#include "stages/lammps/driver_outcome.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps/run_artifact.h"
#include "store/hdf5_artifact.h"
#include "tests/lammps/lammps_scene_support.h"
#include "tests/support/temp_dir.h"

namespace ppipe::lammps {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void quiet(const std::string&) {}

// The step of the newest progress line, or -1.
long progress_step(const fs::path& dir) {
  std::ifstream in(dir / kProgressFileName);
  std::string word;
  double step = -1;
  if (in >> word >> step && word == "step") return static_cast<long>(step);
  return -1;
}

// Starts the driver on `control` and kills it with SIGKILL once its progress
// has passed `kill_after_step`; the run must still have been going.
void run_and_kill(const DriverControl& control, long kill_after_step) {
  write_driver_control(control.run_dir / kControlFileName, control);
  ChildOptions options;
  options.log_file = control.run_dir / kDriverLogFileName;
  options.drop_environment_prefixes = mpi_runtime_environment_prefixes();
  ChildProcess child(driver_command(find_lammps_driver(), control.run_dir / kControlFileName, 1),
                     options);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (progress_step(control.run_dir) < kill_after_step && !child.poll() &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  child.send_signal(SIGKILL);
  const ChildExit exit = child.wait(std::chrono::milliseconds(5), {});
  ASSERT_FALSE(exit.exited) << "the run ended before step " << kill_after_step;
  ASSERT_FALSE(fs::exists(control.run_dir / kOutcomeFileName));
}

// Every dataset of run.h5 that describes the packing and its history.
const std::vector<std::string>& compared_datasets() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"particles/positions",    "particles/image",
                                  "particles/velocities",   "particles/contact_count",
                                  "particles/bonded_count", "box/H",
                                  "box/origin",             "contacts/pairs",
                                  "contacts/overlap",       "contacts/normal_force",
                                  "bonded/pairs",           "bonded/gap",
                                  "timeseries/box_H"};
    for (const auto& column : time_series_columns()) n.push_back("timeseries/" + column);
    return n;
  }();
  return names;
}

void expect_same_run(const fs::path& reference, const fs::path& resumed, const std::string& what) {
  store::Hdf5Reader a(reference / kRunFileName);
  store::Hdf5Reader b(resumed / kRunFileName);
  for (const auto& name : compared_datasets()) {
    const auto x = a.read_doubles(name);
    const auto y = b.read_doubles(name);
    ASSERT_EQ(x.size(), y.size()) << what << ": " << name;
    std::size_t differing = 0;
    for (std::size_t k = 0; k < x.size(); ++k) differing += x[k] != y[k] ? 1 : 0;
    EXPECT_EQ(differing, 0u) << what << ": " << name << " differs in " << differing << " of "
                             << x.size() << " values";
  }
}

// Runs the control `make_control(dir)` makes once through in `reference`,
// then once per kill point in a folder of its own, killed there and resumed;
// every resumed run must end exactly as the uninterrupted one. Returns the
// uninterrupted run's summary.
json expect_resumes_identically(
    const std::function<DriverControl(const fs::path&)>& make_control,
    const std::function<std::vector<long>(const json&)>& kill_points,
    const testing::TempDir& reference, const std::string& what) {
  const json once = run_lammps_driver(make_control(reference.path()), 1, quiet);
  EXPECT_FALSE(once.at("resumed").get<bool>());
  for (long kill_after : kill_points(once)) {
    testing::TempDir dir;
    const DriverControl control = make_control(dir.path());
    run_and_kill(control, kill_after);
    const json s = run_lammps_driver(control, 1, quiet);
    EXPECT_TRUE(s.at("resumed").get<bool>()) << what << " killed after " << kill_after;
    EXPECT_EQ(s.at("steps"), once.at("steps")) << what << " killed after " << kill_after;
    EXPECT_EQ(s.at("precompression_end_step"), once.at("precompression_end_step"));
    EXPECT_EQ(s.at("final"), once.at("final")) << what << " killed after " << kill_after;
    expect_same_run(reference.path(), dir.path(),
                    what + " killed after step " + std::to_string(kill_after));
  }
  return once;
}

TEST(ResumedRun, IsBitIdenticalToTheUninterruptedRun) {
  scenes::point_at_the_driver();
  std::vector<double> upper;
  const DataFileState scene = scenes::bidisperse_scene(200, 5, upper);
  const auto compression = [&](const fs::path& dir, double precompression_factor) {
    write_lammps_data_file(dir / "start.data", scene, "resume identity");
    DriverControl c = scenes::compression_control(dir, upper);
    c.checkpoint_interval = 10000;
    c.barostat.precompression_factor = precompression_factor;
    return c;
  };

  // Compression: checkpoints every 10 000 steps; killed past 12 000
  // (resumes at 10 000), 25 000 (at 20 000) and 41 000 (at 40 000).
  testing::TempDir reference;
  expect_resumes_identically(
      [&](const fs::path& dir) { return compression(dir, 1.0); },
      [](const json& once) {
        EXPECT_GT(once.at("steps").get<long>(), 50000) << "too short to be killed thrice";
        return std::vector<long>{12000, 25000, 41000};
      },
      reference, "compress");

  // A staged compression (first at 10 P, then at P: the fast protocol's
  // path): killed in the first stage, just after the switch, and near the
  // end; the switch itself is replayed from the checkpoint before it.
  testing::TempDir staged_reference;
  expect_resumes_identically(
      [&](const fs::path& dir) { return compression(dir, 10.0); },
      [](const json& once) {
        const long switched = once.at("precompression_end_step").get<long>();
        const long steps = once.at("steps").get<long>();
        EXPECT_GT(switched, 15000) << "the first stage is too short to be killed in";
        EXPECT_GT(steps, switched + 15000) << "the second stage is too short to be killed in";
        return std::vector<long>{switched / 2, switched + 1000, steps - 6000};
      },
      staged_reference, "staged compress");

  // Adhesion on the unstaged packing: checks every 500 steps, checkpoints
  // every 1000, the change criteria 10 times tighter than the scripts' so
  // that the run lasts long enough to be killed three times.
  const RunFinalState compressed = read_run_final_state(reference / kRunFileName);
  testing::TempDir adhered;
  expect_resumes_identically(
      [&](const fs::path& dir) {
        DriverControl c = scenes::adhesion_control(dir, compressed, upper);
        c.check_interval = 500;
        c.checkpoint_interval = 1000;
        c.exit = {{{Criterion::ZeroContactFraction, 0.01},
                   {Criterion::RattlerFractionChange, 1e-3},
                   {Criterion::CoordinationChange, 1e-3}},
                  Combination::All};
        return c;
      },
      [](const json& once) {
        const long steps = once.at("steps").get<long>();
        EXPECT_GE(steps, 3000) << "too short to be killed thrice";
        return std::vector<long>{1200, 2200, steps - 800};
      },
      adhered, "adhere");
}

}  // namespace
}  // namespace ppipe::lammps
