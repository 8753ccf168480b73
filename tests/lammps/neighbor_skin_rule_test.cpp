// The collapse skin of stages/lammps/neighbor_skin_rule.h, by hand: a
// rebuild every kStepsPerRebuild = 20 steps at the far corner's speed.
#include "stages/lammps/neighbor_skin_rule.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ppipe::lammps {
namespace {

std::array<double, 9> cube(double edge, double xy = 0.0) {
  return {edge, xy, 0, 0, edge, 0, 0, 0, edge};
}

TEST(CollapseNeighborSkin, AStillCellKeepsTheBaseSkin) {
  EXPECT_EQ(collapse_neighbor_skin(cube(100), cube(100), 5000, 0.5, 2.0), 0.5);
}

// Every edge 1 shorter over 100 steps: the far corner a + b + c moves by
// sqrt(3) / 100 per step, and 20 steps of it are half the skin.
TEST(CollapseNeighborSkin, ASlowCollapseWidensTheSkinInProportion) {
  EXPECT_NEAR(collapse_neighbor_skin(cube(100), cube(99), 100, 0.5, 2.0),
              2 * 20 * std::sqrt(3.0) / 100, 1e-12);
  // A tilt moves the corner too: xy + 1 over 100 steps.
  EXPECT_NEAR(collapse_neighbor_skin(cube(100), cube(100, 1.0), 100, 0.5, 2.0),
              std::max(0.5, 2 * 20 * 1.0 / 100), 1e-12);
}

TEST(CollapseNeighborSkin, AFastCollapseIsCappedAndOffMeansTheBase) {
  EXPECT_EQ(collapse_neighbor_skin(cube(100), cube(90), 100, 0.5, 2.0), 2.0);
  EXPECT_EQ(collapse_neighbor_skin(cube(100), cube(90), 100, 0.5, 0.0), 0.5);
  EXPECT_EQ(collapse_neighbor_skin(cube(100), cube(90), 100, 0.5, 0.5), 0.5);
  EXPECT_EQ(collapse_neighbor_skin(cube(100), cube(90), 0, 0.5, 2.0), 0.5);
}

}  // namespace
}  // namespace ppipe::lammps
