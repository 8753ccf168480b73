// What --stage accepts: a stage's name (`place`), the recipe section of
// its parameters (`placement`), or the output name it provides
// (`tessellation`), so that whichever name the recipe made familiar works.
#pragma once

#include <string>

#include "stages/registry.h"

namespace ppipe::cli {

// The stage `given` names. When `given` is not the stage's own name, one
// line on stderr says which stage it was taken for. An unknown name throws
// std::invalid_argument listing the stages and the nearest name.
// `option` names the option in those messages ("--stage", "--until").
const stages::Stage& resolve_stage_name(const std::string& given,
                                        const stages::StageRegistry& registry,
                                        const std::string& option = "--stage");

}  // namespace ppipe::cli
