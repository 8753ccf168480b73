// The named protocols of the LAMMPS stages: `compression.protocol` and
// `adhesion.protocol` (docs/lammps-stages.md, "Protocols").
//
//   thesis  exactly the parameter defaults: the thesis authors' published
//           scripts (checks every 25 000 steps, T0 = 40 for 100 000 steps,
//           C < 0.01 and PR < 0.001). Thesis recipes name it, so that their
//           keys and results keep their meaning.
//   fast    the fastest protocol of the run-time-against-error benchmark
//           (tools/bench/protocol_bench.sh, docs/performance.md) whose error
//           in every measured quantity is no larger than the thesis
//           protocol's own, on every benchmark scene.
//
// A preset resolves to ordinary parameter values before the key is computed
// (pipeline/recipe.h, scene_parameters); the preset parameter is out of the
// key, so `protocol: thesis` and no protocol at all with the thesis values
// written out are one key.
#pragma once

#include <vector>

#include "stages/stage.h"

namespace ppipe::stages {

inline constexpr const char* kProtocolParam = "protocol";
inline constexpr const char* kDefaultProtocol = "thesis";

std::vector<ParamPreset> compression_protocols();
std::vector<ParamPreset> adhesion_protocols();

// The `protocol` parameter of a section with these presets.
ParamSpec protocol_param(const std::vector<ParamPreset>& presets);

}  // namespace ppipe::stages
