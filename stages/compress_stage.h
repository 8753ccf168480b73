// Stage `compress` (thesis Sec. 3.1): the placed particles, at rest, are
// compressed by an NPH barostat acting on all six degrees of freedom of the
// periodic triclinic cell at external pressure P, with frictionless Hertz
// contacts and Tsuji damping, until the packing is at rest: Cundall
// parameter C (Eq. 3.2) and kinetic pressure ratio PR (Eq. 3.3) below their
// tolerances. The timestep follows Eq. 3.1 (1/T0 of the Hertz collision
// time at an assumed speed for the first steps, then 1/T at the current
// largest speed). LAMMPS runs in a child process (ppipe-lammps,
// docs/lammps-stages.md), with restart files in the staging folder from
// which a rerun continues.
//
// Output: particles.h5 (particle_artifact.h; positions inside the final
// cell), run.h5 (stages/lammps/run_artifact.h: velocities, image flags,
// unwrapped positions, the contact list with forces, the time series),
// lammps.log, start.data (the LAMMPS data file it started from).
#pragma once

#include "stages/lammps/driver_control.h"
#include "stages/stage.h"

namespace ppipe::stages {

// What a `compression` section (defaults and protocol resolved) asks of the
// driver: the contact model, the barostat, the timestep schedule, the exit
// rule and the run control. The rest (files, cell, identity) comes from
// lammps_stage_control.
void apply_compression_section(const nlohmann::json& section, lammps::DriverControl& control);

class CompressStage final : public Stage {
 public:
  CompressStage();
  const StageSpec& spec() const override { return spec_; }
  StageResult run(const StageContext& context) const override;

 private:
  StageSpec spec_;
};

}  // namespace ppipe::stages
