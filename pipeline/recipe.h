// A recipe: what a campaign is (the blend, the sweep, the replicates, the
// stage parameters, the outputs wanted), read from YAML and validated
// against one schema before anything runs. docs/recipes.md is its manual.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/execution_settings.h"
#include "pipeline/source_location.h"
#include "stages/registry.h"

namespace ppipe::pipeline {

// Bad input. what() is the one line a user sees: "FILE:LINE:COL: message".
class RecipeError : public std::runtime_error {
 public:
  RecipeError(const SourceLocation& where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// One swept parameter: a path into the recipe ("placement.phi0",
// "components.API.mean_um", "sampling.target_n") and its values.
struct SweepAxis {
  std::string path;
  std::vector<nlohmann::json> values;
  std::vector<SourceLocation> value_locations;
  SourceLocation location;  // of the path, the axis's key
};

struct Sweep {
  std::vector<SweepAxis> grid;  // every combination
  std::vector<SweepAxis> zip;   // walked in step; all the same length
  int replicates = 1;
  SourceLocation replicates_location;  // line 0 when not given
};

// The presets of one section, each completed to every parameter any of
// them sets (a preset that leaves one out has its default there), so that
// resolving one preset after another always gives the last one's values.
struct SectionPresets {
  std::string section;
  std::string param;  // the String parameter that names the preset
  std::map<std::string, nlohmann::json> values;  // preset name -> {parameter: value}
};

struct Recipe {
  std::filesystem::path file;
  std::string campaign;
  std::uint64_t seed = 1;
  // Every parameter, defaults filled in: "components" (list) and one
  // object per stage section ("sampling", "placement", ...).
  nlohmann::json params;
  Sweep sweep;
  // "section.name" of every stage parameter the file sets itself: a
  // preset's value never replaces one of these (nor a swept one).
  std::set<std::string> given_paths;
  std::vector<SectionPresets> presets;
  std::vector<std::string> outputs;
  // The file's bytes as read, and the recipe the run uses: the same text,
  // or, with --set overrides, the file with them applied (as YAML that
  // parses back to this recipe). text_digest is of the effective text: it
  // is what the campaign records as its recipe.
  std::string text;
  std::string effective_text;
  std::vector<std::string> overrides;  // "placement.phi0=0.1", as given to --set
  std::string text_digest;  // of effective_text
  SourceLocation components_location;
  // Where the file sets things, for messages about rules across fields:
  // "section" (the section's key), "section.name" (a parameter's value).
  std::map<std::string, SourceLocation> locations;
  // Where the stages run (the `execution:` section); never part of a key.
  ExecutionSettings execution;
};

// Parses and validates; throws RecipeError (syntax, unknown key with the
// nearest valid one, wrong type, out-of-range value, fractions that do not
// add up, impossible N) naming file, line and column.
// `overrides` are --set arguments ("section.param=value", pipeline/
// recipe_overrides.h), applied as if the file said them.
Recipe load_recipe(const std::filesystem::path& file, const stages::StageRegistry& registry,
                   const std::vector<std::string>& overrides = {});
Recipe parse_recipe(const std::string& text, const std::string& file_name,
                    const stages::StageRegistry& registry,
                    const std::vector<std::string>& overrides = {});

// One sweep point: the swept paths and their values, in recipe order.
using SweepPoint = std::vector<std::pair<std::string, nlohmann::json>>;

// Every point of the sweep: the grid's product, times the zip's rows.
std::vector<SweepPoint> sweep_points(const Sweep& sweep);

// Applies a sweep point (path -> value) to a copy of the base parameters.
nlohmann::json apply_sweep_point(const nlohmann::json& params,
                                 const std::vector<std::pair<std::string, nlohmann::json>>& point);

// The parameters of one scene: the base with the sweep point applied and
// every section's preset resolved (the point's own preset if it sweeps one).
nlohmann::json scene_parameters(const Recipe& recipe, const SweepPoint& point);

// Checks what must hold across fields (fractions add up to 1, one kind of
// fraction, number fractions need target_n); `where` locates the message.
void check_blend(const nlohmann::json& params, const SourceLocation& where);

// The fields of one component in `components`.
const std::vector<stages::ParamSpec>& component_fields();

// The most particles this machine's memory can hold through the pipeline.
std::uint64_t max_particles_for_memory();

}  // namespace ppipe::pipeline
