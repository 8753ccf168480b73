// Writing a particle state for other programs: a LAMMPS data file (atom
// style sphere, one atom type per component in recipe order, the periodic
// triclinic box; LAMMPS's read_data and OVITO open it) or CSV for pandas.
#pragma once

#include <ostream>

#include "stages/particle_artifact.h"

namespace ppipe::stages {

// LAMMPS data file, written by the stages' own writer
// (lammps::lammps_data_text). Atom lines are "id type diameter density x y z
// ix iy iz" with density 1, the thesis protocol's (component densities only
// enter the mass-fraction balancing). The cell is the one a LAMMPS stage
// would read: reduced to LAMMPS's tilt limits (the same lattice), each
// position split into a position in that cell and its image flags.
void write_lammps_data(std::ostream& out, const ParticleState& state, const std::string& title);

// CSV with a header: id,component,component_name,diameter,x,y,z.
void write_particle_csv(std::ostream& out, const ParticleState& state);

}  // namespace ppipe::stages
