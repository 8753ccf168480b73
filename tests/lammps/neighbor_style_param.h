// The tests of ppipe/jkr run under both neighbour-list styles: `multi`, as
// the stages run it, and `bin`, the one-size lists it ran with before
// (docs/lammps-stages.md, "Neighbour lists").
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "stages/lammps/driver_control.h"

namespace ppipe::lammps {

inline std::string neighbor_style_name(NeighborStyle style) {
  return style == NeighborStyle::Multi ? "multi" : "bin";
}

inline auto both_neighbor_styles() {
  return ::testing::Values(NeighborStyle::Multi, NeighborStyle::Bin);
}

inline std::string neighbor_style_test_name(const ::testing::TestParamInfo<NeighborStyle>& info) {
  return neighbor_style_name(info.param);
}

}  // namespace ppipe::lammps
