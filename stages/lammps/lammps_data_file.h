// Writing the start state of a LAMMPS stage as a LAMMPS data file (atom
// style sphere, triclinic periodic box), which the driver reads with
// `read_data` and OVITO opens as it is.
//
// Atom i of the state becomes atom ID i + 1 of type types[i] (1-based; the
// stages use one type per component, which changes nothing in the physics:
// every type pair gets the same coefficients) with density 1 (mass
// pi/6 d^3, the thesis authors' scripts). Numbers are written with 17 significant
// digits, so they reach LAMMPS unrounded.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace ppipe::lammps {

struct DataFileState {
  std::vector<std::array<double, 3>> positions;  // inside the cell
  std::vector<double> diameters;
  std::vector<int> types;                         // 1 .. atom_types
  std::vector<std::array<int, 3>> images;         // empty: all zero
  std::vector<std::array<double, 3>> velocities;  // empty: at rest
  std::array<double, 9> box_h{};                  // row-major upper triangular (Eq. 2.16)
  std::array<double, 3> box_origin{};
  int atom_types = 1;
  std::size_t size() const { return diameters.size(); }
};

// The one LAMMPS data-file writer (the stages' start files and `ppipe
// export` both use it): the title as the first line, the header, the box,
// `Atoms # sphere` lines "id type diameter density x y z ix iy iz", and
// `Velocities` when there are any. Throws std::runtime_error if the arrays
// differ in length, a type is out of range, or the box is not upper
// triangular with positive edges.
std::string lammps_data_text(const DataFileState& state, const std::string& title);

// lammps_data_text written atomically (store::write_file_atomic: a temporary
// file created exclusively beside it, then renamed). Throws
// std::runtime_error as lammps_data_text, or if the file cannot be written.
void write_lammps_data_file(const std::filesystem::path& file, const DataFileState& state,
                            const std::string& title);

}  // namespace ppipe::lammps
