// The neighbour skin while the cell collapses (a ppipe addition; the
// thesis's scripts keep 0.5 d_min throughout).
//
// LAMMPS rebuilds the neighbour lists once any atom, or a corner of a
// changing box, has moved half the skin since the last build. Under the
// barostat the atoms move with the box (fix nph remaps them affinely), so
// while a dilute start state collapses a corner moves about |dL| per step
// and the lists are rebuilt every 0.5 skin / |dL| steps, whatever the
// neighbours do. The box edge L grows as N^(1/3) at a given phi, so the
// rebuilds per step do too: at N = 1e5 (L ~ 800 d_min) the compression
// from phi0 = 0.05 spent 84 % of its time building lists, at 2.7 million
// atom-steps/s against 6.3 with a 2 d_min skin (docs/performance.md,
// "Scale"). The rule widens the skin so that a rebuild is due about every
// kStepsPerRebuild steps at the current rate of collapse, within
// [skin, max_skin]; as the packing jams the cell stops and the skin
// returns to the recipe's. The forces are the same with any skin (a list
// holds every pair within cutoff + skin), so only the order of the sums
// and hence the rounding differ.
#pragma once

#include <array>
#include <cstdint>

namespace ppipe::lammps {

inline constexpr double kStepsPerRebuild = 20.0;

// The skin for the next chunk, from the box H (row-major, Eq. 2.16) at the
// last two checks `steps` apart: the far corner's displacement per step,
// |delta(a + b + c)| / steps, times 2 kStepsPerRebuild, clamped to
// [base_skin, max_skin]. max_skin <= base_skin (or steps <= 0) gives base_skin.
double collapse_neighbor_skin(const std::array<double, 9>& previous_box_h,
                              const std::array<double, 9>& current_box_h, std::int64_t steps,
                              double base_skin, double max_skin);

}  // namespace ppipe::lammps
