// Parsing a recipe's YAML and the checks yaml-cpp does not make itself:
// one document only, no key twice in a mapping (yaml-cpp keeps both and
// the first would silently win), every string valid UTF-8.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace ppipe::pipeline {

// The single YAML document of `text`; throws RecipeError at the syntax
// error, at the start of a second document, at a key given twice in one
// mapping (naming the first), or at a scalar that is not UTF-8.
YAML::Node parse_recipe_yaml(const std::string& text, const std::string& file);

}  // namespace ppipe::pipeline
