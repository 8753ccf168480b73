#include "pipeline/recipe_overrides.h"

#include <fmt/format.h>

#include <set>

#include "pipeline/recipe.h"
#include "pipeline/recipe_values.h"
#include "pipeline/recipe_yaml.h"

namespace ppipe::pipeline {

namespace {

// A location that is no line of the file: RecipeError then prints
// "--set placement.phi0=x: message".
SourceLocation at_argument(const std::string& argument) { return {argument, 0, 0}; }

}  // namespace

std::vector<RecipeOverride> parse_overrides(const std::vector<std::string>& assignments,
                                            const stages::StageRegistry& registry) {
  std::vector<RecipeOverride> overrides;
  std::set<std::string> seen;
  for (const std::string& assignment : assignments) {
    RecipeOverride item;
    item.argument = "--set " + assignment;
    const SourceLocation where = at_argument(item.argument);
    const auto equals = assignment.find('=');
    const std::string path = assignment.substr(0, equals);
    const auto dot = path.find('.');
    const std::string head = path.substr(0, dot);
    if (head == "components" || head == "sweep" || head == "execution" || head == "campaign" ||
        head == "seed" || head == "outputs") {
      throw RecipeError(where, fmt::format("--set takes the parameters of the stage sections "
                                           "(section.param); edit the recipe for {}", head));
    }
    if (equals == std::string::npos || dot == std::string::npos ||
        path.find('.', dot + 1) != std::string::npos || dot == 0 || dot + 1 == path.size()) {
      throw RecipeError(where, "expected section.param=value (a stage's recipe section and one "
                               "of its parameters, e.g. placement.phi0=0.1)");
    }
    item.section = path.substr(0, dot);
    item.param = path.substr(dot + 1);
    const stages::StageSpec* spec = nullptr;
    std::vector<std::string> sections;
    for (const stages::Stage* stage : registry.all()) {
      sections.push_back(stage->spec().section);
      if (stage->spec().section == item.section) spec = &stage->spec();
    }
    if (!spec) {
      throw RecipeError(where, fmt::format("unknown key '{}'{}", item.section,
                                           nearest_key_hint(item.section, sections)));
    }
    const stages::ParamSpec* param = nullptr;
    std::vector<std::string> names;
    for (const auto& p : spec->params) {
      names.push_back(p.name);
      if (p.name == item.param) param = &p;
    }
    if (!param) {
      throw RecipeError(where, fmt::format("unknown key '{}' in '{}'{}", item.param, item.section,
                                           nearest_key_hint(item.param, names)));
    }
    if (!seen.insert(path).second) throw RecipeError(where, fmt::format("{} is set twice", path));
    // The value is YAML, as in the file: `0.1`, `true`, `jkr`, `"a b"`.
    try {
      item.value = parse_recipe_yaml(assignment.substr(equals + 1), item.argument);
    } catch (const RecipeError& e) {
      throw RecipeError(where, e.message());
    }
    if (item.value.IsNull() && assignment.size() == equals + 1) {
      throw RecipeError(where, fmt::format("no value for {} after '='", path));
    }
    try {
      convert_value(item.value, *param, path, item.argument);
    } catch (const RecipeError& e) {
      throw RecipeError(where, e.message());
    }
    overrides.push_back(std::move(item));
  }
  return overrides;
}

void apply_overrides(YAML::Node& root, const std::vector<RecipeOverride>& overrides) {
  for (const auto& item : overrides) {
    YAML::Node section = root[item.section];
    if (!section.IsMap()) {
      // Absent, or `placement:` with nothing after it. Anything else (a
      // list, a scalar) is the file's own error, reported as in the file.
      if (section.IsDefined() && !section.IsNull()) continue;
      root[item.section] = YAML::Node(YAML::NodeType::Map);
      section = root[item.section];
    }
    section[item.param] = YAML::Clone(item.value);
  }
}

std::string recipe_yaml_text(const YAML::Node& root) {
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace ppipe::pipeline
