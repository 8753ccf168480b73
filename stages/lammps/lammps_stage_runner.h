// The stage side of a LAMMPS run: writes the control file, starts
// ppipe-lammps (under mpirun or srun when more than one rank is asked for) as a
// child process with its output in the run folder's lammps.log, relays its
// progress line, and turns however it ended into a result or a
// StageFailure: physically invalid for a guard, a missed exit or a LAMMPS
// instability error; a crash for any other LAMMPS error, a signal or an
// unexpected exit. The message is one line with LAMMPS's own words.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stages/lammps/driver_control.h"

namespace ppipe::lammps {

// ppipe-lammps: $PPIPE_LAMMPS_DRIVER if set, else beside the running
// executable (build/ppipe-lammps beside build/ppipe). Throws StageFailure
// if it is not there.
std::filesystem::path find_lammps_driver();

// For a campaign run on this machine (`ppipe run`): copies the driver that
// find_lammps_driver() finds into `copies_dir` as ppipe-lammps-<the first 16
// hex digits of its content digest> (once: a copy of that name is never
// rewritten) and points $PPIPE_LAMMPS_DRIVER at the copy. Every LAMMPS stage
// of the campaign then runs one and the same build, even if a rebuild
// replaces build/ppipe-lammps meanwhile (the workers run the orchestrator's
// own binary for the same reason). Does nothing when $PPIPE_LAMMPS_DRIVER
// is set or no driver is built; if the copy cannot be made (a full disk),
// the stages use the driver where it is.
void pin_lammps_driver(const std::filesystem::path& copies_dir);

// The recipe's rank count, unless $PPIPE_MPI_RANKS (a positive integer)
// overrides it for this run.
int effective_mpi_ranks(int recipe_ranks);

// driver control_file for one rank; for K > 1 under the launcher that
// launch_plan_from_environment() picks (mpi_launch.h: mpirun, or srun
// inside a Slurm allocation; $PPIPE_MPIRUN names another mpirun).
std::vector<std::string> driver_command(const std::filesystem::path& driver,
                                        const std::filesystem::path& control_file, int ranks);

// What an MPI runtime (Open MPI 4 with PMIx) sets in its own process. A
// stage process that ran MPI itself, or was started under mpirun or srun,
// would otherwise make the driver's mpirun or MPI singleton join that job;
// the driver is started without them. User settings (OMPI_MCA_btl and the
// like) pass.
std::vector<std::string> mpi_runtime_environment_prefixes();

// Runs the driver for `control` (its run_dir must exist) and returns the
// summary of outcome.json on success. The run folder keeps lammps.log
// (appended, one header line per attempt) and, on success, run.h5.
nlohmann::json run_lammps_driver(const DriverControl& control, int mpi_ranks,
                                 const std::function<void(const std::string&)>& report_progress);

}  // namespace ppipe::lammps
