#include "pipeline/scene_checks.h"

#include <fmt/format.h>

#include <cstdint>
#include <optional>

#include "pipeline/plan.h"

namespace ppipe::pipeline {

using nlohmann::json;

namespace {

const SweepAxis* swept_axis(const Recipe& recipe, const std::string& path) {
  for (const auto* axes : {&recipe.sweep.grid, &recipe.sweep.zip}) {
    for (const auto& axis : *axes) {
      if (axis.path == path) return &axis;
    }
  }
  return nullptr;
}

std::string section_of(const std::string& path) { return path.substr(0, path.find('.')); }

// The best place to point at for a rule about `paths` (most relevant
// first): a sweep axis that varies one of them, else where the file sets
// one, else the preset that supplied the values, else the section.
SourceLocation location_for(const Recipe& recipe, const stages::StageRegistry& registry,
                            const std::vector<std::string>& paths) {
  for (const auto& path : paths) {
    if (const SweepAxis* axis = swept_axis(recipe, path)) return axis->location;
  }
  for (const auto& path : paths) {
    if (const auto found = recipe.locations.find(path); found != recipe.locations.end()) {
      return found->second;
    }
  }
  for (const auto& path : paths) {
    for (const stages::Stage* stage : registry.all()) {
      const auto& spec = stage->spec();
      if (spec.section != section_of(path) || spec.preset_param.empty()) continue;
      const std::string preset = spec.section + "." + spec.preset_param;
      if (const SweepAxis* axis = swept_axis(recipe, preset)) return axis->location;
      if (const auto found = recipe.locations.find(preset); found != recipe.locations.end()) {
        return found->second;
      }
    }
  }
  for (const auto& path : paths) {
    if (const auto found = recipe.locations.find(section_of(path));
        found != recipe.locations.end()) {
      return found->second;
    }
  }
  return {recipe.file.string(), 1, 1};
}

// Where a message about the blend at a sweep point belongs: the swept
// component field or particle count if there is one, else the components.
SourceLocation blend_location(const Recipe& recipe) {
  SourceLocation where = recipe.components_location;
  for (const auto* axes : {&recipe.sweep.grid, &recipe.sweep.zip}) {
    for (const auto& axis : *axes) {
      if (axis.path.rfind("components.", 0) == 0 || axis.path == "sampling.target_n") {
        where = axis.value_locations.front();
      }
    }
  }
  return where;
}

// How many particles the sample will hold when the recipe fixes it, with
// the words saying why; nullopt when the mass-fraction tolerance decides.
struct KnownCount {
  std::uint64_t n = 0;
  std::string why;
  bool from_target_n = false;
};

std::optional<KnownCount> known_particle_count(const json& params) {
  const json& target_n = params.at("sampling").at("target_n");
  if (!target_n.is_null()) {
    const auto n = target_n.get<std::uint64_t>();
    return KnownCount{n, fmt::format("sampling.target_n = {}", n), true};
  }
  std::uint64_t fixed = 0;
  int free = 0;  // drawn until the tolerance holds
  for (const json& c : params.at("components")) {
    if (c.contains("count") && !c.at("count").is_null()) {
      fixed += c.at("count").get<std::uint64_t>();
    } else if (c.contains("mass_fraction") && c.at("mass_fraction").get<double>() > 0.0) {
      ++free;
    }
  }
  if (free == 0) return KnownCount{fixed, fmt::format("the fixed counts add up to {}", fixed)};
  // One component alone meets any tolerance with its first particle.
  if (free == 1 && fixed == 0) {
    return KnownCount{1, "a blend of one component without sampling.target_n draws 1"};
  }
  return std::nullopt;
}

void check_particle_minimum(const Recipe& recipe, const json& params,
                            const std::vector<const stages::Stage*>& stages) {
  if (!params.contains("sampling")) return;  // a registry without the sample stage
  const stages::Stage* strictest = nullptr;
  for (const stages::Stage* stage : stages) {
    if (!strictest || stage->spec().min_particles > strictest->spec().min_particles) {
      strictest = stage;
    }
  }
  if (!strictest || strictest->spec().min_particles == 0) return;
  const auto known = known_particle_count(params);
  const std::uint64_t minimum = strictest->spec().min_particles;
  if (!known || known->n >= minimum) return;
  SourceLocation where = blend_location(recipe);
  if (known->from_target_n) {
    const SweepAxis* axis = swept_axis(recipe, "sampling.target_n");
    const auto given = recipe.locations.find("sampling.target_n");
    if (axis) {
      where = axis->location;
    } else if (given != recipe.locations.end()) {
      where = given->second;
    }
  }
  throw RecipeError(where, fmt::format("{} particles, too few for stage {}, which needs at "
                                       "least {}{}", known->why, strictest->spec().name, minimum,
                                       known->from_target_n ? "" : " (set sampling.target_n)"));
}

void check_stage_rules(const Recipe& recipe, const stages::StageRegistry& registry,
                       const json& params, const std::vector<const stages::Stage*>& stages) {
  for (const stages::Stage* stage : stages) {
    if (!stage->spec().validate) continue;
    try {
      stage->spec().validate(params);
    } catch (const stages::ParamError& e) {
      throw RecipeError(location_for(recipe, registry, e.paths()), e.what());
    }
  }
}

}  // namespace

void check_scenes(const Recipe& recipe, const stages::StageRegistry& registry) {
  check_blend(recipe.params, recipe.components_location);
  const SourceLocation blend_where = blend_location(recipe);
  for (const SweepPoint& point : sweep_points(recipe.sweep)) {
    const json params = scene_parameters(recipe, point);
    check_blend(params, blend_where);
    const auto stages = stages_needed(recipe.outputs, registry, params);
    check_stage_rules(recipe, registry, params, stages);
    check_particle_minimum(recipe, params, stages);
  }
}

}  // namespace ppipe::pipeline
