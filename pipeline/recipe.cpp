#include "pipeline/recipe.h"

#include <fmt/format.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "pipeline/recipe_file.h"
#include "pipeline/recipe_overrides.h"
#include "pipeline/recipe_values.h"
#include "pipeline/recipe_yaml.h"
#include "pipeline/scene_checks.h"
#include "pipeline/sweep_size.h"
#include "store/digest.h"

namespace ppipe::pipeline {

using nlohmann::json;
using stages::ParamSpec;
using stages::ParamType;

RecipeError::RecipeError(const SourceLocation& where, const std::string& message)
    : std::runtime_error(where.line > 0 ? fmt::format("{}:{}:{}: {}", where.file, where.line,
                                                      where.column, message)
                                        : fmt::format("{}: {}", where.file, message)),
      where_(where),
      message_(message) {}

namespace {

// A name is written into file names, SQL text and terminal lines; a NUL
// would cut it short in every C interface, a newline would split a line.
bool has_control_character(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

// Memory one particle needs through the whole pipeline, generously: the
// LAMMPS stages hold per-atom arrays, neighbour lists with ~15 neighbours
// and contact history; the tessellation holds a Voronoi cell per particle.
constexpr std::uint64_t kBytesPerParticle = 2048;

// Beyond this spread the lognormal of Eqs. 2.1-2.2 spans many decades of
// diameter: no powder is like that, and sampling it to a mass-fraction
// tolerance would need more particles than any machine holds.
constexpr double kMaxStdOverMean = 10.0;

}  // namespace

// The fields of one component; name is required, as are density, mean and
// std; exactly one of mass_fraction and number_fraction.
const std::vector<ParamSpec>& component_fields() {
  static const std::vector<ParamSpec> fields = {
      {.name = "name",
       .type = ParamType::String,
       .default_value = "",
       .doc = "component name, used in sweep paths and tables"},
      {.name = "density_kg_m3",
       .type = ParamType::Float,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "kg/m3",
       .doc = "true density"},
      {.name = "mass_fraction",
       .type = ParamType::Float,
       .min = 0.0,
       .max = 1.0,
       .doc = "mass fraction"},
      {.name = "number_fraction",
       .type = ParamType::Float,
       .min = 0.0,
       .max = 1.0,
       .doc = "number fraction (instead of mass_fraction)"},
      // 1e6 um = 1 m: far beyond any powder, and low enough that the
      // lognormal conversion (which squares these) stays finite.
      {.name = "mean_um",
       .type = ParamType::Float,
       .min = 0.0,
       .min_inclusive = false,
       .max = 1e6,
       .unit = "um",
       .doc = "mean diameter"},
      {.name = "std_um",
       .type = ParamType::Float,
       .min = 0.0,
       .min_inclusive = false,
       .max = 1e6,
       .unit = "um",
       .doc = "standard deviation of the diameter (the lognormal width)"},
      {.name = "truncate_min_um",
       .type = ParamType::Float,
       .min = 0.0,
       .unit = "um",
       .doc = "smallest diameter drawn (optional)"},
      {.name = "truncate_max_um",
       .type = ParamType::Float,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "um",
       .doc = "largest diameter drawn (optional)"},
      {.name = "count",
       .type = ParamType::Int,
       .min = 1.0,
       .unit = "particles",
       .doc = "draw exactly this many of this component and balance the others against it (mass "
              "fractions only; thesis Table E.6)"},
  };
  return fields;
}

namespace {

const std::vector<std::string> kTopLevelCoreKeys = {"campaign", "description", "seed",
                                                    "components", "sweep", "outputs",
                                                    "execution"};

std::vector<std::string> names_of(const std::vector<ParamSpec>& specs) {
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  return names;
}

class Loader {
 public:
  Loader(const std::string& file, const stages::StageRegistry& registry)
      : file_(file), registry_(registry) {}

  Recipe load(const std::string& text, const std::vector<std::string>& assignments) {
    // The overrides are checked before the file's content, so a bad --set
    // is reported as such whatever else the file holds.
    const std::vector<RecipeOverride> overrides = parse_overrides(assignments, registry_);
    YAML::Node root = parse_recipe_yaml(text, file_);
    if (!root.IsMap()) throw RecipeError({file_, 1, 1}, "a recipe must be a YAML mapping");
    for (const auto& item : overrides) {
      overridden_[item.section + "." + item.param] = item.argument;
    }
    apply_overrides(root, overrides);

    Recipe recipe;
    recipe.file = file_;
    recipe.text = text;
    recipe.effective_text = overrides.empty() ? text : recipe_yaml_text(root);
    recipe.overrides = assignments;
    check_keys(root, allowed_top_level_keys(), "");
    const YAML::Node campaign = root["campaign"];
    if (!campaign) throw RecipeError({file_, 1, 1}, "missing 'campaign' (the campaign's name)");
    // `campaign:` with nothing after it (or only a comment) is a null node,
    // which convert_value passes on as "not given" (found by the fuzzer).
    // A null node's mark is the next token's, so the message points at the key.
    if (campaign.IsNull()) {
      SourceLocation where = at(campaign);
      for (auto it = root.begin(); it != root.end(); ++it) {
        const YAML::Node key = it->first;  // a copy: `it->first` is a temporary proxy's
        if (key.IsScalar() && key.Scalar() == "campaign") where = at(key);
      }
      throw RecipeError(where, "campaign has no value (the campaign's name)");
    }
    const ParamSpec campaign_spec{.name = "campaign", .type = ParamType::String};
    recipe.campaign = convert_value(campaign, campaign_spec, "campaign", file_).get<std::string>();
    if (recipe.campaign.empty()) throw RecipeError(at(campaign), "campaign must not be empty");
    if (has_control_character(recipe.campaign)) {
      throw RecipeError(at(campaign), "campaign must not contain control characters (NUL, tab, "
                                      "newline, ...)");
    }
    if (const YAML::Node seed = root["seed"]) {
      ParamSpec spec{"seed", ParamType::Int, 1, 0.0};
      recipe.seed = convert_value(seed, spec, "seed", file_).get<std::uint64_t>();
    }
    recipe.params = json::object();
    recipe.params["components"] = load_components(root, recipe.components_location);
    for (const stages::Stage* stage : registry_.all()) {
      const auto& spec = stage->spec();
      for (auto it = root.begin(); it != root.end(); ++it) {
        if (it->first.Scalar() == spec.section) locations_[spec.section] = at(it->first);
      }
      recipe.params[spec.section] = load_section(root[spec.section], spec);
    }
    check_target_n(recipe.params);
    recipe.presets = section_presets();
    recipe.given_paths = given_paths_;
    recipe.locations = locations_;
    recipe.params = scene_parameters(recipe, {});
    recipe.sweep = load_sweep(root["sweep"], recipe.params);
    for (const auto& axis : recipe.sweep.grid) check_not_overridden(axis);
    for (const auto& axis : recipe.sweep.zip) check_not_overridden(axis);
    recipe.outputs = load_outputs(root["outputs"]);
    std::vector<std::string> stage_names;
    for (const stages::Stage* stage : registry_.all()) stage_names.push_back(stage->spec().name);
    recipe.execution = load_execution_settings(root["execution"], file_, stage_names);
    check_scenes(recipe, registry_);
    return recipe;
  }

 private:
  SourceLocation at(const YAML::Node& node) const { return location_of(node, file_); }

  // A swept value would replace the --set one in every scene.
  void check_not_overridden(const SweepAxis& axis) const {
    const auto found = overridden_.find(axis.path);
    if (found == overridden_.end()) return;
    throw RecipeError({found->second, 0, 0},
                      fmt::format("{} is swept in the recipe (at {}:{}:{}); a swept parameter "
                                  "cannot be set for the run", axis.path, axis.location.file,
                                  axis.location.line, axis.location.column));
  }

  std::vector<std::string> allowed_top_level_keys() const {
    std::vector<std::string> keys = kTopLevelCoreKeys;
    for (const stages::Stage* stage : registry_.all()) keys.push_back(stage->spec().section);
    return keys;
  }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                  const std::string& context) const {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string where = context.empty() ? "" : " in " + context;
      throw RecipeError(at(it->first), fmt::format("unknown key '{}'{}{}", key, where,
                                                   nearest_key_hint(key, allowed)));
    }
  }

  json load_section(const YAML::Node& node, const stages::StageSpec& spec) const {
    json section = json::object();
    if (node && !node.IsNull() && !node.IsMap()) {
      throw RecipeError(at(node), fmt::format("'{}' must be a mapping", spec.section));
    }
    if (node && node.IsMap()) check_keys(node, names_of(spec.params), "'" + spec.section + "'");
    for (const auto& param : spec.params) {
      const std::string path = spec.section + "." + param.name;
      const bool given = node && node.IsMap() && node[param.name];
      if (given) {
        given_paths_.insert(path);
        const auto overridden = overridden_.find(path);
        locations_[path] = overridden == overridden_.end()
                               ? at(node[param.name])
                               : SourceLocation{overridden->second, 0, 0};
      }
      section[param.name] =
          given ? convert_value(node[param.name], param, path, file_) : param.default_value;
    }
    return section;
  }

  json load_components(const YAML::Node& root, SourceLocation& location) const {
    const YAML::Node list = root["components"];
    if (!list) throw RecipeError({file_, 1, 1}, "missing 'components' (the blend)");
    location = at(list);
    locations_["components"] = location;
    if (!list.IsSequence() || list.size() == 0) {
      throw RecipeError(at(list), "'components' must be a non-empty list");
    }
    json components = json::array();
    std::set<std::string> seen;
    for (const YAML::Node& node : list) {
      if (!node.IsMap()) throw RecipeError(at(node), "each component must be a mapping");
      check_keys(node, names_of(component_fields()), "a component");
      json component = json::object();
      for (const auto& field : component_fields()) {
        const YAML::Node value = node[field.name];
        if (!value) continue;
        const std::string path =
            "components[" + std::to_string(components.size()) + "]." + field.name;
        component[field.name] = convert_value(value, field, path, file_);
        if (field.name == "count") check_particle_count(component[field.name], path, at(value));
      }
      for (const char* required : {"name", "density_kg_m3", "mean_um", "std_um"}) {
        if (!component.contains(required)) {
          throw RecipeError(at(node), fmt::format("component {} lacks '{}'",
                                                  components.size() + 1, required));
        }
      }
      const std::string name = component["name"].get<std::string>();
      if (name.empty() || name.find_first_of(". \t[]") != std::string::npos ||
          has_control_character(name)) {
        throw RecipeError(at(node["name"]),
                          "a component name must be non-empty, without dots, spaces or brackets");
      }
      if (!seen.insert(name).second) {
        throw RecipeError(at(node["name"]), fmt::format("component '{}' appears twice", name));
      }
      const bool by_mass = component.contains("mass_fraction");
      const bool by_number = component.contains("number_fraction");
      if (by_mass == by_number) {
        throw RecipeError(at(node), fmt::format("component '{}' needs exactly one of "
                                                "mass_fraction and number_fraction", name));
      }
      components.push_back(component);
    }
    return components;
  }

  // The spec of a sweepable path, or an error with the nearest valid path.
  const ParamSpec& resolve_path(const std::string& path, const json& params,
                                const YAML::Node& node) const {
    std::vector<std::string> known;
    for (const stages::Stage* stage : registry_.all()) {
      for (const auto& p : stage->spec().params) {
        known.push_back(stage->spec().section + "." + p.name);
        if (path == known.back()) return p;
      }
    }
    for (const auto& c : params["components"]) {
      for (const auto& field : component_fields()) {
        if (field.name == "name") continue;
        known.push_back("components." + c["name"].get<std::string>() + "." + field.name);
        if (path == known.back()) return field;
      }
    }
    throw RecipeError(at(node), fmt::format("cannot sweep '{}': no such parameter{}", path,
                                            nearest_key_hint(path, known)));
  }

  std::vector<SweepAxis> load_axes(const YAML::Node& node, const json& params,
                                   std::set<std::string>& seen) const {
    std::vector<SweepAxis> axes;
    if (!node) return axes;
    if (!node.IsMap()) throw RecipeError(at(node), "a sweep's grid and zip are mappings");
    for (auto it = node.begin(); it != node.end(); ++it) {
      SweepAxis axis;
      axis.path = it->first.Scalar();
      axis.location = at(it->first);
      const ParamSpec& spec = resolve_path(axis.path, params, it->first);
      if (!seen.insert(axis.path).second) {
        throw RecipeError(at(it->first), fmt::format("'{}' is swept twice", axis.path));
      }
      if (!it->second.IsSequence() || it->second.size() == 0) {
        throw RecipeError(at(it->second),
                          fmt::format("the values of '{}' must be a non-empty list", axis.path));
      }
      const bool counts_particles =
          axis.path == "sampling.target_n" ||
          (axis.path.rfind("components.", 0) == 0 && spec.name == "count");
      // A copy of the handle: yaml-cpp's it->second goes through a temporary
      // proxy, and a range-for over it would read the node after the proxy
      // is gone (AddressSanitizer: stack-use-after-scope).
      const YAML::Node values = it->second;
      for (const YAML::Node& value : values) {
        axis.values.push_back(convert_value(value, spec, axis.path, file_));
        axis.value_locations.push_back(at(value));
        if (counts_particles) check_particle_count(axis.values.back(), axis.path, at(value));
      }
      axes.push_back(std::move(axis));
    }
    return axes;
  }

  Sweep load_sweep(const YAML::Node& node, const json& params) const {
    Sweep sweep;
    if (!node || node.IsNull()) return sweep;
    if (!node.IsMap()) throw RecipeError(at(node), "'sweep' must be a mapping");
    check_keys(node, {"grid", "zip", "replicates"}, "'sweep'");
    std::set<std::string> seen;
    sweep.grid = load_axes(node["grid"], params, seen);
    sweep.zip = load_axes(node["zip"], params, seen);
    for (const auto& axis : sweep.zip) {
      if (axis.values.size() != sweep.zip.front().values.size()) {
        throw RecipeError(at(node["zip"]),
                          fmt::format("the lists in 'zip' must have one length: '{}' has {}, "
                                      "'{}' has {}", sweep.zip.front().path,
                                      sweep.zip.front().values.size(), axis.path,
                                      axis.values.size()));
      }
    }
    if (const YAML::Node replicates = node["replicates"]) {
      ParamSpec spec{.name = "replicates",
       .type = ParamType::Int,
       .default_value = 1,
       .min = 1.0,
       .max = 100000.0};
      sweep.replicates = convert_value(replicates, spec, "sweep.replicates", file_).get<int>();
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.Scalar() == "replicates") sweep.replicates_location = at(it->first);
      }
    }
    SourceLocation sweep_location = at(node);
    check_sweep_size(sweep, sweep_location);
    return sweep;
  }

  std::vector<std::string> load_outputs(const YAML::Node& node) const {
    const std::vector<std::string> known = registry_.output_names();
    if (!node) return known;  // a recipe that names no outputs wants everything
    if (!node.IsSequence() || node.size() == 0) {
      throw RecipeError(at(node), "'outputs' must be a non-empty list of output names");
    }
    std::vector<std::string> outputs;
    for (const YAML::Node& item : node) {
      const std::string name = item.IsScalar() ? item.Scalar() : "";
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        throw RecipeError(at(item), fmt::format("unknown output '{}'{}", name,
                                                nearest_key_hint(name, known)));
      }
      outputs.push_back(name);
    }
    return outputs;
  }

  // A particle count is checked where it is written: later, in the blend
  // or in a scene, its location would be lost.
  void check_particle_count(const json& value, const std::string& path,
                            const SourceLocation& where) const {
    if (value.is_null()) return;
    const auto n = value.get<std::int64_t>();
    const std::uint64_t limit = max_particles_for_memory();
    if (n > 0 && static_cast<std::uint64_t>(n) > limit) {
      throw RecipeError(where, fmt::format("{} = {} is more particles than this machine's "
                                           "memory can hold (about {})", path, n, limit));
    }
  }

  void check_target_n(const json& params) const {
    if (!params.contains("sampling")) return;  // a registry without the sample stage
    const auto where = locations_.find("sampling.target_n");
    if (where == locations_.end()) return;  // the default: none
    check_particle_count(params["sampling"]["target_n"], "sampling.target_n", where->second);
  }

  // Every stage's presets, completed (SectionPresets).
  std::vector<SectionPresets> section_presets() const {
    std::vector<SectionPresets> tables;
    for (const stages::Stage* stage : registry_.all()) {
      const stages::StageSpec& spec = stage->spec();
      if (spec.presets.empty()) continue;
      SectionPresets table{spec.section, spec.preset_param, {}};
      std::set<std::string> controlled;
      for (const auto& preset : spec.presets) {
        for (const auto& item : preset.values.items()) controlled.insert(item.key());
      }
      for (const auto& preset : spec.presets) {
        json values = json::object();
        for (const auto& name : controlled) {
          const auto param = std::find_if(spec.params.begin(), spec.params.end(),
                                          [&](const ParamSpec& p) { return p.name == name; });
          if (param == spec.params.end()) {
            throw std::logic_error(fmt::format("preset {}.{} = {} sets unknown parameter {}",
                                               spec.section, spec.preset_param, preset.name, name));
          }
          values[name] = preset.values.contains(name) ? preset.values[name] : param->default_value;
        }
        table.values[preset.name] = std::move(values);
      }
      tables.push_back(std::move(table));
    }
    return tables;
  }

  std::string file_;
  const stages::StageRegistry& registry_;
  mutable std::set<std::string> given_paths_;  // filled as load_section reads the file
  mutable std::map<std::string, SourceLocation> locations_;  // Recipe::locations
  std::map<std::string, std::string> overridden_;  // "section.param" -> its --set argument
};

}  // namespace

std::vector<std::vector<std::pair<std::string, json>>> sweep_points(const Sweep& sweep) {
  std::vector<std::vector<std::pair<std::string, json>>> points = {{}};
  for (const auto& axis : sweep.grid) {
    std::vector<std::vector<std::pair<std::string, json>>> next;
    for (const auto& partial : points) {
      for (const auto& value : axis.values) {
        auto point = partial;
        point.emplace_back(axis.path, value);
        next.push_back(std::move(point));
      }
    }
    points = std::move(next);
  }
  if (!sweep.zip.empty()) {
    std::vector<std::vector<std::pair<std::string, json>>> next;
    for (const auto& partial : points) {
      for (size_t row = 0; row < sweep.zip.front().values.size(); ++row) {
        auto point = partial;
        for (const auto& axis : sweep.zip) point.emplace_back(axis.path, axis.values[row]);
        next.push_back(std::move(point));
      }
    }
    points = std::move(next);
  }
  return points;
}

json apply_sweep_point(const json& params, const std::vector<std::pair<std::string, json>>& point) {
  json result = params;
  for (const auto& [path, value] : point) {
    const auto dot = path.find('.');
    const std::string head = path.substr(0, dot);
    const std::string rest = path.substr(dot + 1);
    if (head == "components") {
      const auto second = rest.find('.');
      const std::string name = rest.substr(0, second);
      const std::string field = rest.substr(second + 1);
      for (auto& c : result["components"]) {
        if (c["name"] == name) c[field] = value;
      }
    } else {
      result[head][rest] = value;
    }
  }
  return result;
}

json scene_parameters(const Recipe& recipe, const SweepPoint& point) {
  json params = apply_sweep_point(recipe.params, point);
  for (const SectionPresets& table : recipe.presets) {
    json& section = params[table.section];
    const auto chosen = table.values.find(section.at(table.param).get<std::string>());
    if (chosen == table.values.end()) continue;  // the schema allows only known names
    for (const auto& item : chosen->second.items()) {
      const std::string path = table.section + "." + item.key();
      const bool swept = std::any_of(point.begin(), point.end(),
                                     [&](const auto& axis) { return axis.first == path; });
      if (!swept && recipe.given_paths.count(path) == 0) section[item.key()] = item.value();
    }
  }
  return params;
}

void check_blend(const json& params, const SourceLocation& where) {
  const json& components = params.at("components");
  const bool by_number = components.at(0).contains("number_fraction");
  const char* fraction = by_number ? "number_fraction" : "mass_fraction";
  double sum = 0;
  for (const auto& c : components) {
    if (c.contains("number_fraction") != by_number) {
      throw RecipeError(where, "all components must give the same kind of fraction "
                               "(mass_fraction or number_fraction)");
    }
    sum += c.at(fraction).get<double>();
    const bool has_min = c.contains("truncate_min_um");
    const bool has_max = c.contains("truncate_max_um");
    if (by_number && c.contains("count")) {
      throw RecipeError(where, fmt::format("component '{}': a fixed count goes with mass "
                                           "fractions, not number fractions",
                                           c["name"].get<std::string>()));
    }
    if (has_min && has_max &&
        c["truncate_min_um"].get<double>() >= c["truncate_max_um"].get<double>()) {
      throw RecipeError(where, fmt::format("component '{}': truncate_min_um must be below "
                                           "truncate_max_um", c["name"].get<std::string>()));
    }
  }
  if (std::abs(sum - 1.0) > 1e-6) {
    throw RecipeError(where, fmt::format("the {}s add up to {:.9g}, not 1 (within 1e-6)",
                                         fraction, sum));
  }
  std::uint64_t fixed = 0;
  for (const auto& c : components) {
    const double ratio = c.at("std_um").get<double>() / c.at("mean_um").get<double>();
    if (!(ratio <= kMaxStdOverMean)) {
      throw RecipeError(where, fmt::format("component '{}': std_um / mean_um = {:.3g}; at most {} "
                                           "(a lognormal that wide spans many decades of "
                                           "diameter)", c["name"].get<std::string>(), ratio,
                                           kMaxStdOverMean));
    }
    if (c.contains("count") && !c["count"].is_null()) fixed += c["count"].get<std::uint64_t>();
  }
  const std::uint64_t limit = max_particles_for_memory();
  if (fixed > limit) {
    throw RecipeError(where, fmt::format("the fixed counts add up to {} particles, more than this "
                                         "machine's memory can hold (about {})", fixed, limit));
  }
  if (!params.contains("sampling")) return;  // a registry without the sample stage
  const json& target_n = params.at("sampling").at("target_n");
  if (by_number && target_n.is_null()) {
    throw RecipeError(where, "number fractions need sampling.target_n (how many particles)");
  }
}

std::uint64_t max_particles_for_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 100'000'000;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size) /
         kBytesPerParticle;
}

Recipe parse_recipe(const std::string& text, const std::string& file_name,
                    const stages::StageRegistry& registry,
                    const std::vector<std::string>& overrides) {
  Recipe recipe = Loader(file_name, registry).load(text, overrides);
  recipe.text_digest = store::digest_hex(recipe.effective_text);
  return recipe;
}

Recipe load_recipe(const std::filesystem::path& file, const stages::StageRegistry& registry,
                   const std::vector<std::string>& overrides) {
  Recipe recipe = parse_recipe(read_recipe_text(file), file.string(), registry, overrides);
  recipe.file = file;
  return recipe;
}

}  // namespace ppipe::pipeline
