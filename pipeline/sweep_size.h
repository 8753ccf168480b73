// The size of a sweep, counted before any point is built: a grid of a few
// long axes multiplies to more scenes than memory holds, and building them
// first would fail with bad_alloc instead of a message.
#pragma once

#include <cstdint>

#include "pipeline/recipe.h"

namespace ppipe::pipeline {

// More scenes than any campaign needs (bimodal-nsweep.yaml has 1760) and
// few enough to plan in memory: each scene holds a copy of its parameters.
inline constexpr std::uint64_t kMaxScenes = 100'000;

// Throws RecipeError when grid product x zip length x replicates exceeds
// kMaxScenes, at the key (an axis, or replicates) that takes the running
// product over the limit.
void check_sweep_size(const Sweep& sweep, const SourceLocation& sweep_location);

}  // namespace ppipe::pipeline
