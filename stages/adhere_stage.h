// Stage `adhere` (thesis Sec. 3.1, Appendix A.1-A.2): after compression the
// barostat is removed (NVE, the cell fixed), the contact model becomes the
// adhesive JKR of the project's pair style ppipe/jkr with the surface
// energy of Eq. A.1, and the particles without a contact are set moving at
// the release speed (10 v_s / sqrt(3), v_s the sticking-velocity bound of
// Appendix A.1), so that the fines suspended in the pores find a neighbour
// and stick. The timestep is Eq. 3.1 at the largest speed after the release
// (or the impact speed of the JKR equilibrium overlap, if larger) and stays
// fixed (Sec. 3.1: updating it made the runs unstable). The run
// ends by the exit rule of the thesis authors' published scripts (zero-contact fraction, and
// the relative changes of the rattler fraction and of Z between checks);
// which criterion ended it is recorded.
//
// Switched off with adhesion.enabled = false: the analysis then reads the
// compress output (packing_source.h).
//
// Output: as compress (particles.h5, run.h5 with the bonded-beyond-contact
// pairs, lammps.log, start.data).
#pragma once

#include <nlohmann/json.hpp>

#include "stages/stage.h"

namespace ppipe::stages {

// gamma as the stage takes it from its recipe section (`adhesion`, defaults
// filled in): `surface_energy` if given, else Eq. A.1 from
// `equilibrium_relative_overlap` with the modulus `surface_energy_modulus`
// names (E, as the thesis authors' scripts, or E*). Stage `packing` uses the
// same rule to find the pairs ppipe/jkr holds together beyond contact.
double adhesion_surface_energy(const nlohmann::json& adhesion_section);

// The relative overlap delta_e / r at which a JKR contact of one of the
// sample's smallest spheres (radius r) with a much larger sphere is at rest
// (thesis Appendix A.1: delta_e = A (gamma/E*)^(2/3) R*^(1/3), R* -> r): the
// `equilibrium_relative_overlap` eps itself when gamma is Eq. A.1's with E*,
// 2^(2/3) eps with the scripts' E. The stage's one timestep resolves at
// least this overlap (TimestepSchedule::min_resolved_relative_overlap).
double adhesion_equilibrium_relative_overlap(double surface_energy, double youngs_modulus,
                                             double poisson_ratio, double smallest_diameter);

class AdhereStage final : public Stage {
 public:
  AdhereStage();
  const StageSpec& spec() const override { return spec_; }
  StageResult run(const StageContext& context) const override;

 private:
  StageSpec spec_;
};

}  // namespace ppipe::stages
