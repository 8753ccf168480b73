// How the LAMMPS driver's ranks are started: the launcher a setting picks
// inside and outside a Slurm allocation, and the argument vector of each,
// word for word.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <optional>

#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps/mpi_launch.h"
#include "stages/stage.h"
#include "tests/support/temp_dir.h"

namespace ppipe::lammps {
namespace {

using Argv = std::vector<std::string>;

// Sets (or, with nullopt, unsets) an environment variable for one scope.
class ScopedVariable {
 public:
  ScopedVariable(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedVariable() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(MpiLauncher, AutoIsSrunInsideAnAllocationWithSrunElseMpirun) {
  EXPECT_EQ(choose_mpi_launcher("auto", true, true), MpiLauncher::Srun);
  EXPECT_EQ(choose_mpi_launcher("auto", true, false), MpiLauncher::Mpirun);
  EXPECT_EQ(choose_mpi_launcher("auto", false, true), MpiLauncher::Mpirun);
  EXPECT_EQ(choose_mpi_launcher("mpirun", true, true), MpiLauncher::Mpirun);
  EXPECT_EQ(choose_mpi_launcher("srun", false, true), MpiLauncher::Srun);
  EXPECT_FALSE(choose_mpi_launcher("mpiexec", true, true));
}

TEST(MpiLauncher, EachLaunchersArgumentVector) {
  const LaunchPlan mpirun{MpiLauncher::Mpirun, "mpirun", false};
  EXPECT_EQ(launch_command(mpirun, "/b/ppipe-lammps", "/r/control.json", 1),
            (Argv{"/b/ppipe-lammps", "/r/control.json"}));
  EXPECT_EQ(launch_command(mpirun, "/b/ppipe-lammps", "/r/control.json", 4),
            (Argv{"mpirun", "--oversubscribe", "-np", "4", "/b/ppipe-lammps", "/r/control.json"}));
  const LaunchPlan root{MpiLauncher::Mpirun, "/opt/ompi/bin/mpirun", true};
  EXPECT_EQ(launch_command(root, "/b/ppipe-lammps", "/r/control.json", 2),
            (Argv{"/opt/ompi/bin/mpirun", "--oversubscribe", "-np", "2", "--allow-run-as-root",
                  "/b/ppipe-lammps", "/r/control.json"}));
  const LaunchPlan srun{MpiLauncher::Srun, "srun", true};
  EXPECT_EQ(launch_command(srun, "/b/ppipe-lammps", "/r/control.json", 3),
            (Argv{"srun", "--ntasks=3", "--cpus-per-task=1", "--kill-on-bad-exit=1",
                  "/b/ppipe-lammps", "/r/control.json"}));
  // One rank is the driver alone, whatever the launcher.
  EXPECT_EQ(launch_command(srun, "/b/ppipe-lammps", "/r/control.json", 1),
            (Argv{"/b/ppipe-lammps", "/r/control.json"}));
}

class MpiLaunchEnvironment : public ::testing::Test {
 protected:
  void SetUp() override {
    // A directory with an executable "srun", for a PATH that has one.
    const auto srun = dir_.path() / "srun";
    std::ofstream(srun) << "#!/bin/sh\nexit 0\n";
    ::chmod(srun.c_str(), 0755);
  }
  std::string path_with_srun() const { return dir_.path().string() + ":/usr/bin:/bin"; }
  std::string path_without_srun() const { return (dir_.path() / "none").string(); }
  testing::TempDir dir_;
};

TEST_F(MpiLaunchEnvironment, TheSettingTheAllocationAndThePathDecide) {
  const bool root = ::geteuid() == 0;
  const std::string root_flag = "--allow-run-as-root";
  {
    // In a Slurm job, with srun on the PATH: auto is srun.
    ScopedVariable setting(kMpiLauncherVariable, std::nullopt);
    ScopedVariable job("SLURM_JOB_ID", "42");
    ScopedVariable path("PATH", path_with_srun());
    EXPECT_EQ(driver_command("/b/d", "/r/c.json", 2),
              (Argv{"srun", "--ntasks=2", "--cpus-per-task=1", "--kill-on-bad-exit=1", "/b/d",
                    "/r/c.json"}));
  }
  {
    // The site or recipe says mpirun: mpirun, inside the job too, and
    // $PPIPE_MPIRUN still names the program.
    ScopedVariable setting(kMpiLauncherVariable, "mpirun");
    ScopedVariable job("SLURM_JOB_ID", "42");
    ScopedVariable path("PATH", path_with_srun());
    ScopedVariable program("PPIPE_MPIRUN", "/opt/mpi/bin/mpirun");
    Argv expected = {"/opt/mpi/bin/mpirun", "--oversubscribe", "-np", "2"};
    if (root) expected.push_back(root_flag);
    expected.insert(expected.end(), {"/b/d", "/r/c.json"});
    EXPECT_EQ(driver_command("/b/d", "/r/c.json", 2), expected);
  }
  {
    // Outside an allocation auto is mpirun.
    ScopedVariable setting(kMpiLauncherVariable, "auto");
    ScopedVariable job("SLURM_JOB_ID", std::nullopt);
    ScopedVariable path("PATH", path_with_srun());
    ScopedVariable program("PPIPE_MPIRUN", std::nullopt);
    EXPECT_EQ(launch_plan_from_environment().launcher, MpiLauncher::Mpirun);
    EXPECT_EQ(launch_plan_from_environment().program, "mpirun");
  }
  {
    // srun asked for where there is none, and an unknown setting: one line each.
    ScopedVariable job("SLURM_JOB_ID", "42");
    ScopedVariable path("PATH", path_without_srun());
    {
      ScopedVariable setting(kMpiLauncherVariable, "auto");
      EXPECT_EQ(launch_plan_from_environment().launcher, MpiLauncher::Mpirun);
    }
    {
      ScopedVariable setting(kMpiLauncherVariable, "srun");
      EXPECT_THROW(launch_plan_from_environment(), stages::StageFailure);
    }
    ScopedVariable setting(kMpiLauncherVariable, "mpiexec");
    try {
      driver_command("/b/d", "/r/c.json", 2);
      FAIL() << "an unknown launcher was accepted";
    } catch (const stages::StageFailure& e) {
      EXPECT_STREQ(e.what(), "$PPIPE_MPI_LAUNCHER must be auto, mpirun or srun, not 'mpiexec'");
    }
    // One rank needs no launcher, so no setting is read.
    EXPECT_EQ(driver_command("/b/d", "/r/c.json", 1), (Argv{"/b/d", "/r/c.json"}));
  }
}

}  // namespace
}  // namespace ppipe::lammps
