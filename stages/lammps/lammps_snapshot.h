// The particle state of a running LAMMPS instance gathered on every rank
// (lammps_gather_atoms), ordered by atom ID, with the cell and the thermo
// pressure. Every rank then holds the same numbers, so every rank reaches
// the same decisions from them without further communication.
#pragma once

#include <cstdint>

#include "stages/geometry/periodic_cell.h"
#include "stages/lammps/packing_monitor.h"

namespace ppipe::lammps {

struct LammpsSnapshot {
  GatheredAtoms atoms;
  geometry::PeriodicCell cell = geometry::PeriodicCell::cube(1.0);
  bool box_finite = true;
  double pressure = 0.0;  // thermo `press`, if read
  std::int64_t atom_count = 0;
  std::int64_t step = 0;
};

// `handle` from lammps_open_no_mpi. Atom IDs must be 1..N (read_data of a
// stage's data file). If the box is not finite the cell stays a unit cube
// and box_finite is false. The pressure is read only `with_pressure`: it is
// current only after a run that ended with a thermo output (not one
// stopped by fix halt), and reading it otherwise ends the process.
LammpsSnapshot gather_snapshot(void* handle, bool with_pressure = true);

// LAMMPS's current step number.
std::int64_t current_step(void* handle);

// Every atom's type (1 .. ntypes, the components in recipe order), in atom
// ID order, and ntypes; collective, like gather_snapshot.
std::vector<int> gather_types(void* handle);
int atom_type_count(void* handle);

// The box as the row-major H of Eq. 2.16.
std::array<double, 9> box_matrix(const geometry::PeriodicCell& cell);

}  // namespace ppipe::lammps
