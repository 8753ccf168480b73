// What the compress and adhere stages share on the stage side: turning a
// particle state (particles.h5) into the LAMMPS data file a run starts from,
// and the driver's run.h5 back into the stage's outputs and results.
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stages/geometry/periodic_cell.h"
#include "stages/lammps/driver_control.h"
#include "stages/lammps/lammps_data_file.h"
#include "stages/lammps/run_artifact.h"
#include "stages/particle_artifact.h"
#include "stages/stage.h"

namespace ppipe::stages {

// Both LAMMPS stages: a LAMMPS upgrade re-runs them (it is part of the key).
inline constexpr const char* kLammpsToolIdentity = "lammps 20210929";
// The data file a run starts from, kept in the run folder and the output.
inline constexpr const char* kLammpsStartDataName = "start.data";

geometry::PeriodicCell periodic_cell_of_state(const ParticleState& state);

// The ranks the driver runs with for `section.mpi_ranks` at `particles`
// particles, $PPIPE_MPI_RANKS first. In a campaign the orchestrator has
// already put a count in place of `auto` (capped by the executor and the
// recipe); a stage run without one caps `auto` by this machine's cores.
int lammps_stage_ranks(const nlohmann::json& section, std::size_t particles);

// What compress and adhere set alike in their driver control: the phase,
// the run's identity and folders, the atom types and collection intervals
// of `start`, the run control of `section` (lammps_stage_params.h), the
// smallest diameter and timestep fraction of Eq. 3.1, and the worker's pid
// to watch. Each stage adds its contact model, barostat, timestep schedule
// and exit rule.
lammps::DriverControl lammps_stage_control(const std::string& phase, const nlohmann::json& section,
                                           const ParticleState& start,
                                           const StageContext& context,
                                           const std::filesystem::path& run_dir);

// The data file content: the cell reduced to LAMMPS's tilt limits
// (PeriodicCell::reduced), positions wrapped into it with image flags that
// keep x + H n, the unwrapped positions, as they were; one atom type per
// component (LAMMPS output and OVITO can tell them apart; the physics is
// the same for all); optional velocities and image flags of the state's
// own cell (empty: at rest, zero).
lammps::DataFileState lammps_start_state(const ParticleState& state,
                                         const std::vector<std::array<double, 3>>& velocities,
                                         const std::vector<std::array<int, 3>>& images);

// `before` with the run's final cell and positions (wrapped into it).
ParticleState packing_after_run(const ParticleState& before, const lammps::RunFinalState& run);

// After a successful run: writes particles.h5, moves run.h5 and copies
// lammps.log and start.data from the run folder into the output folder,
// and returns the results (n_total and lammps_stage_results.h).
StageResult finish_lammps_stage(const nlohmann::json& summary, const ParticleState& before,
                                const std::filesystem::path& run_dir, const StageContext& context);

}  // namespace ppipe::stages
