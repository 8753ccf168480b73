// The one vocabulary of stages as a Markdown table: each stage's name, the
// recipe section of its parameters, the output name `outputs:` requests,
// and what it reads. `ppipe schema` prints it first; docs/recipes.md
// holds the same table (a test keeps them equal).
#pragma once

#include <string>

#include "stages/registry.h"

namespace ppipe::pipeline {

std::string stage_names_markdown(const stages::StageRegistry& registry);

}  // namespace ppipe::pipeline
