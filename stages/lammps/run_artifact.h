// run.h5: what a LAMMPS stage (compress, adhere) records of its run beside
// the particles.h5 that every packing stage writes. The driver writes it
// (rank 0) with the stage's identity attributes; the stage publishes it.
//
//   particles/positions            (N, 3) float64, as LAMMPS held them at the
//                                  end (particle i is LAMMPS atom i + 1)
//   particles/image                (N, 3) int32, LAMMPS image flags n
//   particles/unwrapped_positions  (N, 3) float64, positions + H n: the
//                                  trajectory's continuous coordinates
//   particles/velocities           (N, 3) float64
//   particles/diameters            (N)    float64
//   particles/contact_count        (N)    int32, overlapping contacts
//   particles/bonded_count         (N)    int32, JKR pairs bonded beyond contact
//   box/H                          (3, 3) float64, row-major (Eq. 2.16)
//   box/origin                     (3)    float64
//   contacts/pairs                 (M, 2) int32, i <= j
//   contacts/image                 (M, 3) int32, cell translation of j's image
//   contacts/overlap               (M)    float64, (d_i + d_j)/2 - distance > 0
//   contacts/normal_force          (M)    float64, > 0 repulsive
//   bonded/pairs, bonded/image     (B, 2), (B, 3) int32
//   bonded/gap                     (B)    float64, distance - (d_i + d_j)/2 >= 0
//   bonded/normal_force            (B)    float64 (tensile: < 0)
//   timeseries/<column>            (T)    float64, columns of driver_state.h
//   timeseries/box_H               (T, 3, 3) float64
//   timeseries/contact_numbers     (T, C, 32) int32: particles of component c
//                                  with z contacts at each check, the last
//                                  bin z >= 31 (contact_classes.h)
//   attributes: phase, steps
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stages/lammps/driver_state.h"
#include "stages/lammps/packing_monitor.h"
#include "store/hdf5_artifact.h"

namespace ppipe::lammps {

inline constexpr const char* kRunFileName = "run.h5";

void write_run_file(const std::filesystem::path& file, const store::ArtifactIdentity& identity,
                    const std::string& phase, const geometry::PeriodicCell& cell,
                    const GatheredAtoms& atoms, const PackingAnalysis& analysis,
                    const std::vector<TimeSeriesRow>& rows);

// The final state as a following stage needs it.
struct RunFinalState {
  std::vector<std::array<double, 3>> positions;  // as LAMMPS held them
  std::vector<std::array<int, 3>> images;
  std::vector<std::array<double, 3>> velocities;
  std::vector<double> diameters;
  std::vector<int> contact_counts;
  std::array<double, 9> box_h{};
  std::array<double, 3> box_origin{};
  std::size_t size() const { return diameters.size(); }
};

// Throws std::runtime_error if the file is unreadable or inconsistent.
RunFinalState read_run_final_state(const std::filesystem::path& file);

}  // namespace ppipe::lammps
