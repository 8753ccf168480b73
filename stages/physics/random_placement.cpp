#include "stages/physics/random_placement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace ppipe::physics {
namespace {

// One level of the grid: a dense array of cells, each the head of a linked
// list of the particles placed in it.
struct GridLevel {
  double max_diameter = 0;
  int cells_per_side = 1;
  double cell_length = 0;
  std::vector<std::int64_t> head;  // first particle of each cell, -1 if empty
};

class MultiLevelGrid {
 public:
  MultiLevelGrid(const std::vector<double>& level_upper, const std::vector<std::size_t>& counts,
                 double box_length, std::size_t particle_count)
      : box_length_(box_length), next_(particle_count, -1) {
    for (std::size_t l = 0; l < level_upper.size(); ++l) {
      GridLevel level;
      level.max_diameter = level_upper[l];
      // Cells at least one largest diameter wide, and no more cells than
      // about twice the level's particles: a sparse level (a few huge
      // spheres, or small ones at phi0 = 0.05) would otherwise cost memory
      // without saving checks.
      // Clamped before the cast: a tiny level in a huge box would overflow int.
      const double fitting = std::min(std::floor(box_length / level.max_diameter), 1.0e6);
      const int by_size = std::max(1, static_cast<int>(fitting));
      const int by_count =
          std::max(1, static_cast<int>(std::ceil(std::cbrt(2.0 * static_cast<double>(counts[l])))));
      level.cells_per_side = std::min(by_size, by_count);
      level.cell_length = box_length / level.cells_per_side;
      const auto n = static_cast<std::size_t>(level.cells_per_side);
      level.head.assign(n * n * n, -1);
      levels_.push_back(std::move(level));
    }
  }

  std::size_t level_of(double diameter) const {
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      if (diameter <= levels_[l].max_diameter) return l;
    }
    return levels_.size() - 1;
  }

  void insert(std::size_t particle, const std::array<double, 3>& x, double diameter) {
    GridLevel& level = levels_[level_of(diameter)];
    const std::size_t cell = cell_index(level, x);
    next_[particle] = level.head[cell];
    level.head[cell] = static_cast<std::int64_t>(particle);
  }

  // Whether a sphere at x with diameter d overlaps any placed sphere.
  bool overlaps(const std::array<double, 3>& x, double d,
                const std::vector<std::array<double, 3>>& positions,
                const std::vector<double>& diameters) const {
    for (const GridLevel& level : levels_) {
      const double reach = 0.5 * (d + level.max_diameter);
      int lo[3], count[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = static_cast<int>(std::floor((x[a] - reach) / level.cell_length));
        const int hi = static_cast<int>(std::floor((x[a] + reach) / level.cell_length));
        count[a] = std::min(hi - lo[a] + 1, level.cells_per_side);  // never visit a cell twice
      }
      const int n = level.cells_per_side;
      for (int i = 0; i < count[0]; ++i) {
        const int cx = wrap(lo[0] + i, n);
        for (int j = 0; j < count[1]; ++j) {
          const int cy = wrap(lo[1] + j, n);
          for (int k = 0; k < count[2]; ++k) {
            const int cz = wrap(lo[2] + k, n);
            const std::size_t cell = (static_cast<std::size_t>(cx) * n + cy) * n + cz;
            for (std::int64_t p = level.head[cell]; p >= 0; p = next_[p]) {
              const auto q = static_cast<std::size_t>(p);
              const double contact = 0.5 * (d + diameters[q]);
              if (squared_periodic_distance(x, positions[q]) < contact * contact) return true;
            }
          }
        }
      }
    }
    return false;
  }

 private:
  static int wrap(int i, int n) { return ((i % n) + n) % n; }

  std::size_t cell_index(const GridLevel& level, const std::array<double, 3>& x) const {
    std::size_t c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = static_cast<std::size_t>(
          wrap(static_cast<int>(std::floor(x[a] / level.cell_length)), level.cells_per_side));
    }
    const auto n = static_cast<std::size_t>(level.cells_per_side);
    return (c[0] * n + c[1]) * n + c[2];
  }

  // Minimum-image distance in the cube: two spheres overlap through some
  // periodic image exactly when they overlap through the nearest one.
  double squared_periodic_distance(const std::array<double, 3>& a,
                                   const std::array<double, 3>& b) const {
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      double delta = a[k] - b[k];
      delta -= box_length_ * std::round(delta / box_length_);
      sum += delta * delta;
    }
    return sum;
  }

  double box_length_;
  std::vector<GridLevel> levels_;
  std::vector<std::int64_t> next_;
};

}  // namespace

double cubic_box_length(const std::vector<double>& diameters, double packing_fraction) {
  double solid = 0;
  for (double d : diameters) solid += d * d * d;
  return std::cbrt(M_PI / (6.0 * packing_fraction) * solid);
}

Placement place_randomly(const PlacementRequest& request, RandomStream& stream,
                         const std::function<void(std::size_t)>& progress) {
  const auto& d = request.diameters;
  const std::size_t n = d.size();
  if (n == 0) throw PlacementError("no particles to place");
  if (!(request.packing_fraction > 0 && request.packing_fraction < 1)) {
    throw PlacementError("phi0 must lie in (0, 1)");
  }
  Placement result;
  result.box_length = cubic_box_length(d, request.packing_fraction);
  const double d_max = *std::max_element(d.begin(), d.end());
  if (d_max >= result.box_length) {
    throw PlacementError("the largest particle (diameter " + std::to_string(d_max) +
                         ") does not fit in the periodic box of side " +
                         std::to_string(result.box_length) + " at phi0 = " +
                         std::to_string(request.packing_fraction) +
                         ": it would overlap its own image; use more particles or lower phi0");
  }

  std::vector<double> levels = request.level_upper;
  if (levels.empty() || levels.back() < d_max) levels.push_back(d_max);
  std::vector<std::size_t> counts(levels.size(), 0);
  for (double di : d) {
    std::size_t l = 0;
    while (l + 1 < levels.size() && di > levels[l]) ++l;
    ++counts[l];
  }
  MultiLevelGrid grid(levels, counts, result.box_length, n);

  // Largest first; equal diameters keep their sample order, so the result
  // depends only on the sample and the seed.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] > d[b]; });

  result.positions.assign(n, {0, 0, 0});
  std::size_t placed = 0;
  for (std::size_t particle : order) {
    bool done = false;
    for (std::uint64_t attempt = 0; attempt < request.max_attempts_per_particle; ++attempt) {
      ++result.attempts;
      const std::array<double, 3> x = {stream.uniform01() * result.box_length,
                                       stream.uniform01() * result.box_length,
                                       stream.uniform01() * result.box_length};
      if (!grid.overlaps(x, d[particle], result.positions, d)) {
        result.positions[particle] = x;
        grid.insert(particle, x, d[particle]);
        done = true;
        break;
      }
    }
    if (!done) {
      throw PlacementError("could not place particle " + std::to_string(placed + 1) + " of " +
                           std::to_string(n) + " (diameter " + std::to_string(d[particle]) +
                           ") in " + std::to_string(request.max_attempts_per_particle) +
                           " attempts: phi0 = " + std::to_string(request.packing_fraction) +
                           " is too high to place this sample; lower it");
    }
    ++placed;
    if (progress && placed % 100000 == 0) progress(placed);
  }
  double solid = 0;
  for (double di : d) solid += M_PI / 6.0 * di * di * di;
  result.packing_fraction = solid / std::pow(result.box_length, 3);
  return result;
}

}  // namespace ppipe::physics
