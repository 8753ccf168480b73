// What this ppipe binary is: its version, the commit it was built from,
// its build type and the versions of the libraries that compute results
// (LAMMPS, Voro++, HDF5). A campaign records them (pipeline/provenance.h).
#pragma once

#include <string>

namespace ppipe::pipeline {

struct BuildInfo {
  std::string version;      // "0.1.0", the CMake project's
  std::string git_commit;   // 40 hex digits, "+uncommitted-changes" when the tree was dirty
  std::string build_type;   // "Release"
  std::string lammps;       // the LAMMPS library linked (its CMake package version)
  std::string voro;         // Voro++ (from the system package; its headers carry none)
  std::string hdf5;         // the HDF5 library in use, asked at run time
};

const BuildInfo& build_info();

}  // namespace ppipe::pipeline
