// The LAMMPS input lines of a stage run, generated from its control file.
// Units lj, lengths in smallest diameters, unit mass density
// (the thesis authors' published scripts); docs/lammps-stages.md says why each line is there.
#pragma once

#include <filesystem>
#include <string>

#include "stages/lammps/driver_control.h"

namespace ppipe::lammps {

// A new run: the prerequisites of the contact models, a periodic box and
// the start state from the data file.
std::string fresh_setup_commands(const DriverControl& control);

// A resumed run: the state (box, atoms, velocities, timestep, the
// barostat's own variables) from a restart file.
std::string resume_setup_commands(const std::filesystem::path& restart_file);

// Everything that is not stored in a restart file, for both cases: the
// pair style, the neighbour lists (neighbor_commands), the integrator (NPH
// on all six cell degrees of freedom, or NVE), and the thermo output.
std::string model_commands(const DriverControl& control);
// The integrator: fix nph/sphere with the barostat (compress) or nve/sphere.
std::string integrator_command(const BarostatSettings& barostat);

// The neighbour lists: multi-level with the collection intervals of
// Appendix B.2 (the interval bounds are diameters), or one bin size for all
// when `style` is Bin.
std::string neighbor_commands(const NeighborSettings& n);

std::string timestep_command(double timestep);

// The run stops early (fix halt, error soft) once the cell volume exceeds
// `volume_limit` (checked every step) or the total kinetic energy exceeds
// `kinetic_energy_limit` (every kHaltCheckSteps steps): a blown-up run is
// caught at once, before its exploding cell makes each step take seconds.
std::string halt_limit_commands(double kinetic_energy_limit, double volume_limit);
inline constexpr int kHaltCheckSteps = 10;

// The fix ID of the integrator; a restart file restores the barostat's
// state only into a fix of the same ID and style.
inline constexpr const char* kIntegratorFixId = "integrate";

}  // namespace ppipe::lammps
