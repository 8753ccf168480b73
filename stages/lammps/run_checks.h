// What the driver decides from each analysed state, as plain functions of
// numbers (the driver loop only gathers, calls these and acts): the
// time-series row, the exit criteria's values, the guards and their
// one-line reasons, and the exit report.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "stages/lammps/driver_state.h"
#include "stages/lammps/exit_criteria.h"
#include "stages/lammps/packing_monitor.h"

namespace ppipe::lammps {

// The row for a check; PR is Eq. 3.3 with LAMMPS's pressure, as the thesis.
TimeSeriesRow time_series_row(const DriverState& state, const PackingAnalysis& analysis,
                              double lammps_pressure, const std::array<double, 9>& box_h);

// C, PR and the zero-contact fraction of the row, and the relative changes
// of the rattler fraction and Z: since the previous check (change_window
// 0), or since the row change_window steps before this one in the time
// series (step 0 included); +inf when there is none yet.
CriterionValues criterion_values(const TimeSeriesRow& row, const PackingAnalysis& analysis,
                                 const DriverState& state, std::int64_t change_window = 0);

// The kinetic energy of a packing of this total mass whose every particle
// moved at the impact speed at which a Hertz collision of two of the
// smallest spheres overlaps by `unstable_relative_overlap` of their radius
// (hertz_impact_speed_for_overlap). A packing with more is exploding, and
// its collisions would pass the overlap guard anyway. Unit density.
double exploding_kinetic_energy(double total_mass, double smallest_diameter,
                                double effective_modulus, double unstable_relative_overlap);

// Guards after a chunk; a reason, or nothing when all is well.
std::optional<std::string> lost_atoms(std::int64_t step, std::int64_t atoms,
                                      std::int64_t initial_atoms);
std::optional<std::string> unstable_state(std::int64_t step, bool box_finite, double pressure,
                                          const PackingAnalysis& analysis,
                                          double unstable_relative_overlap);
// Of the packing when the exit rule holds (Sec. 3.1's limit on the result).
std::optional<std::string> final_overlap_too_large(std::int64_t step,
                                                   const PackingAnalysis& analysis,
                                                   double max_relative_overlap);

// Why fix halt stopped a chunk, from the gathered state (the halt
// variables cannot be read between runs): atoms missing from the gather,
// the cell past its limit, or else the kinetic energy.
struct HaltLimits {
  double volume_limit = 0.0;
  double initial_volume = 0.0;
  double kinetic_energy_limit = 0.0;
  double unstable_relative_overlap = 0.0;
};
std::string halt_reason(std::int64_t step, double timestep, const GatheredAtoms& atoms,
                        bool box_finite, double volume, const HaltLimits& limits);

// [{criterion, value (null if not finite), tolerance, satisfied, fired}].
nlohmann::json criteria_report(const ExitRule& rule, const ExitDecision& decision,
                               const CriterionValues& values);

}  // namespace ppipe::lammps
