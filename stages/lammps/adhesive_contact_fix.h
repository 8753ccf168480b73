// Per-atom memory of which partners an atom is in adhesive contact with.
//
// A JKR contact has hysteresis: it forms when two spheres touch
// (overlap >= 0) and persists on the tensile branch down to the critical
// negative overlap -delta_c (thesis Sec. 2.2.1.2, Fig. 2.1). Whether a pair at
// a negative overlap attracts therefore depends on its past, which this fix
// stores as, for each owned atom, the sorted atom IDs of its current partners.
//
// The lists live in a LAMMPS Fix so that they travel with their atoms: LAMMPS
// calls grow/copy (when it resizes or sorts its per-atom arrays) and
// pack/unpack_exchange (when an atom migrates to another MPI rank). IDs, not
// local indices, name the partners, so neighbour-list rebuilds need no
// bookkeeping; a partner that has left a neighbour list (beyond reach) has
// already been erased by the pair style on its way out.
//
// The lists are also written into restart files (restart_peratom), and a
// run resumed from one gets them back when the pair style creates this fix
// again under the same ID and style: LAMMPS hands the fix the values it
// stored per atom (Modify::add_fix -> unpack_restart), so the pairs held in
// tension beyond touching at a checkpoint are still held after a resume.
#pragma once

#include <string>
#include <vector>

#include "stages/lammps/lammps_headers.h"

namespace ppipe::lammps {

class AdhesiveContactFix : public LAMMPS_NS::Fix {
 public:
  // The style name to register in Modify's fix map, and the fix ID the pair
  // style creates it under.
  static constexpr const char* kStyleName = "PPIPE/ADHESIVE/CONTACTS";
  static constexpr const char* kFixId = "PPIPE_ADHESIVE_CONTACTS";

  AdhesiveContactFix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~AdhesiveContactFix() override;

  int setmask() override { return 0; }  // no per-step work of its own

  // Contact state of owned atom `local_index` with the atom whose ID is
  // `partner_id`.
  bool in_contact(int local_index, LAMMPS_NS::tagint partner_id) const;
  void set_contact(int local_index, LAMMPS_NS::tagint partner_id, bool in_contact);

  // Number of partners stored for an owned atom (for tests and diagnostics).
  int partner_count(int local_index) const;
  // The IDs of an owned atom's partners, sorted.
  const std::vector<LAMMPS_NS::tagint>& partners(int local_index) const {
    return partners_[local_index];
  }

  // LAMMPS per-atom array callbacks.
  void grow_arrays(int nmax) override;
  void copy_arrays(int from, int to, int delflag) override;
  void set_arrays(int local_index) override;
  int pack_exchange(int local_index, double* buffer) override;
  int unpack_exchange(int local_index, double* buffer) override;
  // Restart files: per atom, 1 + the partner count values, the first of
  // them that total (LAMMPS's layout for per-atom restart data).
  int pack_restart(int local_index, double* buffer) override;
  void unpack_restart(int local_index, int nth) override;
  int size_restart(int local_index) override;
  int maxsize_restart() override;  // collective: the largest over all ranks
  double memory_usage() override;

 private:
  std::vector<std::vector<LAMMPS_NS::tagint>> partners_;
  int longest_list_ = 0;  // sets maxexchange: 1 count + the IDs
};

}  // namespace ppipe::lammps
