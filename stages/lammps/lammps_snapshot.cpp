#include "stages/lammps/lammps_snapshot.h"

#include <lammps/library.h>
#include <lammps/lmptype.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "stages/lammps/adhesive_contact_fix.h"
#include "stages/lammps/lammps_headers.h"

namespace ppipe::lammps {

namespace {

// lammps_gather_atoms takes a non-const name.
template <typename T>
std::vector<T> gather(void* handle, const char* name, int type, int count, std::size_t n) {
  std::vector<T> data(static_cast<std::size_t>(count) * n);
  std::string writable = name;
  lammps_gather_atoms(handle, writable.data(), type, count, data.data());
  return data;
}

// The pairs in ppipe/jkr's contact memory, from every rank: each owned atom
// lists its partners' IDs, and the pair is taken from the atom with the
// smaller ID (both hold it). Indices are IDs - 1, the gather's order.
std::optional<std::vector<AtomPair>> gather_adhesive_memory(void* handle) {
  auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(handle);
  const int index = lmp->modify->find_fix(AdhesiveContactFix::kFixId);
  if (index < 0) return std::nullopt;
  const auto* memory = dynamic_cast<const AdhesiveContactFix*>(lmp->modify->fix[index]);
  if (!memory) return std::nullopt;
  std::vector<long long> mine;  // flattened (first, second)
  const LAMMPS_NS::tagint* tag = lmp->atom->tag;
  for (int i = 0; i < lmp->atom->nlocal; ++i) {
    for (const LAMMPS_NS::tagint partner : memory->partners(i)) {
      if (tag[i] <= partner) {
        mine.push_back(static_cast<long long>(tag[i]) - 1);
        mine.push_back(static_cast<long long>(partner) - 1);
      }
    }
  }
  int ranks = 1;
  MPI_Comm_size(lmp->world, &ranks);
  const int my_count = static_cast<int>(mine.size());
  const auto rank_count = static_cast<std::size_t>(ranks);
  std::vector<int> counts(rank_count), offsets(rank_count);
  MPI_Allgather(&my_count, 1, MPI_INT, counts.data(), 1, MPI_INT, lmp->world);
  int total = 0;
  for (int r = 0; r < ranks; ++r) {
    offsets[static_cast<std::size_t>(r)] = total;
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<long long> all(static_cast<std::size_t>(total));
  MPI_Allgatherv(mine.data(), my_count, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(),
                 MPI_LONG_LONG, lmp->world);
  std::vector<AtomPair> pairs;
  pairs.reserve(all.size() / 2);
  for (std::size_t k = 0; k + 1 < all.size(); k += 2) {
    pairs.emplace_back(static_cast<std::uint32_t>(all[k]), static_cast<std::uint32_t>(all[k + 1]));
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

LammpsSnapshot gather_snapshot(void* handle, bool with_pressure) {
  LammpsSnapshot s;
  s.atom_count = static_cast<std::int64_t>(lammps_get_natoms(handle));
  s.step = current_step(handle);
  const auto n = static_cast<std::size_t>(s.atom_count);
  // type 1 = double, 0 = int; "image" with count 3 comes unpacked.
  const auto x = gather<double>(handle, "x", 1, 3, n);
  const auto v = gather<double>(handle, "v", 1, 3, n);
  const auto radius = gather<double>(handle, "radius", 1, 1, n);
  const auto image = gather<int>(handle, "image", 0, 3, n);
  s.atoms.positions.resize(n);
  s.atoms.velocities.resize(n);
  s.atoms.images.resize(n);
  s.atoms.diameters.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.atoms.positions[i] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
    s.atoms.velocities[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    s.atoms.images[i] = {image[3 * i], image[3 * i + 1], image[3 * i + 2]};
    s.atoms.diameters[i] = 2.0 * radius[i];
  }

  double lo[3], hi[3], xy = 0, yz = 0, xz = 0;
  int periodicity[3], box_change = 0;
  lammps_extract_box(handle, lo, hi, &xy, &yz, &xz, periodicity, &box_change);
  geometry::CellShape shape{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], xy, xz, yz};
  for (double value : {lo[0], lo[1], lo[2], shape.lx, shape.ly, shape.lz, xy, xz, yz}) {
    if (!std::isfinite(value)) s.box_finite = false;
  }
  if (s.box_finite && shape.lx > 0 && shape.ly > 0 && shape.lz > 0) {
    s.cell = geometry::PeriodicCell({lo[0], lo[1], lo[2]}, shape);
  } else {
    s.box_finite = false;
  }
  if (with_pressure) s.pressure = lammps_get_thermo(handle, "press");
  s.atoms.adhesive_memory = gather_adhesive_memory(handle);
  return s;
}

std::int64_t current_step(void* handle) {
  return static_cast<std::int64_t>(
      *static_cast<LAMMPS_NS::bigint*>(lammps_extract_global(handle, "ntimestep")));
}

std::vector<int> gather_types(void* handle) {
  return gather<int>(handle, "type", 0, 1, static_cast<std::size_t>(lammps_get_natoms(handle)));
}

int atom_type_count(void* handle) { return lammps_extract_setting(handle, "ntypes"); }

std::array<double, 9> box_matrix(const geometry::PeriodicCell& cell) {
  const auto& s = cell.shape();
  return {s.lx, s.xy, s.xz, 0.0, s.ly, s.yz, 0.0, 0.0, s.lz};
}

}  // namespace ppipe::lammps
