#include "pipeline/cli/stage_name.h"

#include <cstdio>
#include <stdexcept>

#include "pipeline/cli/closest_name.h"

namespace ppipe::cli {

const stages::Stage& resolve_stage_name(const std::string& given,
                                        const stages::StageRegistry& registry,
                                        const std::string& option) {
  if (const auto* stage = registry.find(given)) return *stage;
  // Stage names win over aliases (checked above), sections over outputs.
  const stages::Stage* by_alias = nullptr;
  std::string alias_kind;
  for (const auto* stage : registry.all()) {
    if (stage->spec().section == given) {
      by_alias = stage;
      alias_kind = "the recipe section of";
      break;
    }
  }
  if (!by_alias) {
    if ((by_alias = registry.provider_of(given))) alias_kind = "the output of";
  }
  if (by_alias) {
    std::fprintf(stderr, "ppipe: %s %s is %s stage '%s'\n", option.c_str(), given.c_str(),
                 alias_kind.c_str(), by_alias->spec().name.c_str());
    return *by_alias;
  }
  std::vector<std::string> names, aliases;
  std::string listed;
  for (const auto* stage : registry.all()) {
    const auto& spec = stage->spec();
    names.push_back(spec.name);
    listed += (listed.empty() ? "" : ", ") + spec.name;
    if (!spec.section.empty()) aliases.push_back(spec.section);
    for (const auto& output : spec.provides) aliases.push_back(output);
  }
  std::vector<std::string> every = names;
  every.insert(every.end(), aliases.begin(), aliases.end());
  std::string message = option + ": no stage named '" + given + "'";
  if (const auto near = closest_name(given, every)) message += "; did you mean '" + *near + "'?";
  message += " (stages: " + listed + "; a stage's recipe section or output name works too)";
  throw std::invalid_argument(message);
}

}  // namespace ppipe::cli
