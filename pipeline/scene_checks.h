// The checks a recipe must pass at every sweep point, on the parameters
// the scene will run with (presets and sweep resolved): the blend adds up,
// every planned stage's own rules across its parameters hold, and a LAMMPS
// stage gets enough particles to pack. Run by the loader, so a recipe that
// would fail a stage later is refused before anything runs.
#pragma once

#include "pipeline/recipe.h"
#include "stages/registry.h"

namespace ppipe::pipeline {

// Throws RecipeError at the key the rule is about (its sweep axis when it
// is swept, else where the file sets it, else its section).
void check_scenes(const Recipe& recipe, const stages::StageRegistry& registry);

}  // namespace ppipe::pipeline
