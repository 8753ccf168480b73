// How the LAMMPS driver is started with K > 1 ranks: by Open MPI's mpirun,
// or by Slurm's srun inside the job's allocation. The choice is a setting
// (`execution.mpi_launcher` of the recipe, or $PPIPE_MPI_LAUNCHER of the
// site, which wins): mpirun, srun, or auto = srun when the stage runs
// inside a Slurm allocation and srun is on the PATH, else mpirun. The
// commands are argument vectors, never shell text.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ppipe::lammps {

enum class MpiLauncher { Mpirun, Srun };

// The environment variable that carries the setting to the stage process
// (the orchestrator sets it from the recipe unless the site has).
inline constexpr const char* kMpiLauncherVariable = "PPIPE_MPI_LAUNCHER";

// "auto", "mpirun" and "srun": the settings there are.
const std::vector<std::string>& mpi_launcher_settings();

// The launcher for `setting` ("auto", "mpirun" or "srun"); nothing for any
// other word.
std::optional<MpiLauncher> choose_mpi_launcher(const std::string& setting,
                                               bool in_slurm_allocation, bool srun_found);

struct LaunchPlan {
  MpiLauncher launcher = MpiLauncher::Mpirun;
  std::string program;   // "mpirun" ($PPIPE_MPIRUN names another), or "srun"
  bool as_root = false;  // Open MPI's mpirun refuses root unless told
};

// The driver's argument vector with `ranks` ranks:
//   1 rank:  driver control_file (an MPI singleton; no launcher)
//   mpirun:  program --oversubscribe -np K [--allow-run-as-root] driver control_file
//   srun:    program --ntasks=K --cpus-per-task=1 --kill-on-bad-exit=1 driver control_file
// srun starts the ranks as a job step of the allocation (which ppipe asked
// for K tasks); its MPI plug-in is the site's default or $SLURM_MPI_TYPE.
std::vector<std::string> launch_command(const LaunchPlan& plan,
                                        const std::filesystem::path& driver,
                                        const std::filesystem::path& control_file, int ranks);

// The plan for this process: the setting from $PPIPE_MPI_LAUNCHER (unset:
// auto), a Slurm allocation when $SLURM_JOB_ID is set, srun looked up on
// $PATH, $PPIPE_MPIRUN, the effective user. Throws StageFailure for an
// unknown setting, or srun asked for and not found.
LaunchPlan launch_plan_from_environment();

}  // namespace ppipe::lammps
