// `--set section.param=value`: a recipe value overridden for one run, as
// if the file said it. Each override is checked by the same rules as the
// file (the known sections and parameters, the parameter's type and range,
// the rules across fields), and an error names the --set argument instead
// of a line of the file. The recipe a run uses is then the file with the
// overrides applied: its effective recipe (Recipe::effective_text).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "stages/registry.h"

namespace ppipe::pipeline {

struct RecipeOverride {
  std::string argument;  // "--set placement.phi0=0.1", as messages name it
  std::string section;   // "placement"
  std::string param;     // "phi0"
  YAML::Node value;      // the value, parsed as a YAML scalar
};

// Parses and checks `assignments` ("section.param=value" each): the form,
// the section (a stage's recipe section), the parameter, the value's type
// and range, and no path twice. Throws RecipeError naming the argument.
std::vector<RecipeOverride> parse_overrides(const std::vector<std::string>& assignments,
                                            const stages::StageRegistry& registry);

// Writes each override into the recipe's YAML tree (creating the section
// when the file has none), replacing what the file says there.
void apply_overrides(YAML::Node& root, const std::vector<RecipeOverride>& overrides);

// The YAML text of a recipe tree, for the effective recipe of a run with
// overrides: it parses back to the same recipe.
std::string recipe_yaml_text(const YAML::Node& root);

}  // namespace ppipe::pipeline
