#include "stages/lammps/neighbor_skin_rule.h"

#include <algorithm>
#include <cmath>

namespace ppipe::lammps {

double collapse_neighbor_skin(const std::array<double, 9>& previous, const std::array<double, 9>& current,
                              std::int64_t steps, double base_skin, double max_skin) {
  if (!(max_skin > base_skin) || steps <= 0) return base_skin;
  // a + b + c: the sums of H's columns (a, b, c are its columns, Eq. 2.16).
  double squared = 0.0;
  for (int row = 0; row < 3; ++row) {
    const double was = previous[3 * row] + previous[3 * row + 1] + previous[3 * row + 2];
    const double is = current[3 * row] + current[3 * row + 1] + current[3 * row + 2];
    squared += (is - was) * (is - was);
  }
  const double per_step = std::sqrt(squared) / static_cast<double>(steps);
  if (!std::isfinite(per_step)) return base_skin;
  return std::clamp(2.0 * kStepsPerRebuild * per_step, base_skin, max_skin);
}

}  // namespace ppipe::lammps
