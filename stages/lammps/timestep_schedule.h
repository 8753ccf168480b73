// When and how the driver sets the DEM timestep (thesis Sec. 3.1, Eqs. 2.10
// and 3.1, with the schedule of the thesis authors' published scripts): a
// fraction 1/T0 of the Hertz collision time of the two smallest spheres at
// an assumed speed for the first steps, then 1/T of it at the current
// largest particle speed, recomputed at a fixed interval.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace ppipe::lammps {

struct TimestepSchedule {
  double initial_fraction = 40.0;        // T0
  std::int64_t initial_steps = 100000;   // steps run at T0; 0: start at T
  double initial_max_speed = 0.5;        // v_max assumed for the first dt; <= 0: measure it
  double fraction = 10.0;                // T
  std::int64_t update_interval = 25000;  // recompute every this many steps; 0: never
  // Also resolve the stiffest existing contact: the speed in Eq. 3.1 is at
  // least the impact speed whose Hertz collision reaches the current
  // largest relative overlap (for the two smallest spheres). Without it a
  // packing at rest (v_max -> 0) would get an ever longer timestep.
  bool resolve_contact_stiffness = true;
  // With resolve_contact_stiffness, the relative overlap resolved is at
  // least this (0: only the packing's own). Adhesion sets the JKR
  // equilibrium overlap of the two smallest spheres (thesis Appendix A.1):
  // its contacts are pulled towards that overlap from the first step, even
  // when the compressed packing's overlaps are far smaller and nothing was
  // released (docs/stability.md, "What the stress suite found").
  double min_resolved_relative_overlap = 0.0;
  double smallest_diameter = 1.0;  // of the sample (1 after normalisation)
  // An update may raise dt by at most this factor (it may lower it by any).
  // Eq. 3.1 sees the particles' own speeds, not the cell's: when the
  // schedule switches from T0 to T while the barostat is still collapsing
  // the cell, v_max is tiny and dt jumps (27-fold for 1000 unit spheres,
  // which then blew up when the cell hit the jammed state with dt = 1.19;
  // the same packing jammed safely at dt < 1). Doubling per update reaches
  // the Eq. 3.1 value in a few updates once the packing has settled.
  double max_growth_per_update = 2.0;
  // The growth limit while the cell still moves (0: off, the limit above
  // always). The particles' own speeds say nothing of the cell: while the
  // barostat's cell swings by tens of per cent between updates (a
  // monodisperse packing at 5000-step updates: phi 0.20, 0.36, 0.22), Eq.
  // 3.1 sees slow particles and asks for ever longer steps, and doubling at
  // every update loses atoms when the cell comes back (docs/stability.md,
  // finding 2). So an update whose cell volume ranged by more than
  // settled_volume_change (relative, over the update interval before it)
  // may raise dt by at most this, and only a settled cell by
  // max_growth_per_update.
  double unsettled_growth_per_update = 0.0;
  double settled_volume_change = 0.02;
};

nlohmann::json to_json(const TimestepSchedule& schedule);
TimestepSchedule timestep_schedule_from_json(const nlohmann::json& json);

// Whether the schedule sets a new timestep after `step` steps (step > 0):
// at the end of the initial period, and every update_interval after it.
bool timestep_update_due(const TimestepSchedule& schedule, std::int64_t step);

// The speed that enters Eq. 3.1: the largest particle speed, raised to the
// overlap-equivalent impact speed when resolve_contact_stiffness is set (of
// the larger of max_relative_overlap and min_resolved_relative_overlap).
// When both are zero (nothing moves, nothing touches) the assumed initial
// speed is used, or 1 if there is none.
double timestep_reference_speed(const TimestepSchedule& schedule, double effective_modulus,
                                double max_speed, double max_relative_overlap);

// Eq. 3.1 for the period `step` is in: before initial_steps, fraction T0
// and the assumed initial speed (reference_speed if there is none); from
// initial_steps on, fraction T and reference_speed.
double scheduled_timestep(const TimestepSchedule& schedule, double effective_modulus,
                          std::int64_t step, double reference_speed);

// The relative range (max - min) / min of the cell volumes seen over the
// update interval before an update (the checks at steps >= step -
// update_interval, the current one included); 0 for fewer than two.
double relative_volume_range(const std::vector<double>& volumes);

// The most an update may raise dt: max_growth_per_update, or
// unsettled_growth_per_update when that is set and the cell's volume
// ranged by more than settled_volume_change over the interval.
double timestep_growth_limit(const TimestepSchedule& schedule, double volume_range);

// `proposed` limited to `growth_limit` times `current` (the dt in force; 0
// before the first, which is never limited).
double limited_timestep(double current, double proposed, double growth_limit);

}  // namespace ppipe::lammps
