#include "pipeline/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>

#include "pipeline/stage_key.h"
#include "store/digest.h"

namespace ppipe::pipeline {

using nlohmann::json;

namespace {

std::string short_name(const std::string& path) {
  if (path.rfind("components.", 0) == 0) return path.substr(11);
  return path.substr(path.rfind('.') + 1);
}

std::string point_text(const SweepPoint& point) {
  std::string text;
  for (const auto& [path, value] : point) text += path + "=" + canonical_json(value) + ";";
  return text;
}

// The recipe roots a stage reads: its section and its extra reads.
std::vector<std::string> read_roots(const stages::StageSpec& spec) {
  std::vector<std::string> roots = {spec.section};
  roots.insert(roots.end(), spec.extra_reads.begin(), spec.extra_reads.end());
  return roots;
}

bool path_under(const std::string& path, const std::string& root) {
  return path == root || path.rfind(root + ".", 0) == 0;
}

// The key fields a stage contributes itself (name, version, tool, the
// parameters it reads) and, in `params`, what it is handed to run with.
KeyInput own_key_input(const stages::StageSpec& spec, const json& scene_params, json& params) {
  KeyInput key_input;
  key_input.stage = spec.name;
  key_input.stage_version = spec.version;
  key_input.tool_identity = spec.tool_identity;
  params = json::object();
  params[spec.section] = scene_params.at(spec.section);
  for (const auto& param : spec.params) {
    if (param.affects_result) {
      key_input.params.emplace_back(spec.section + "." + param.name,
                                    params[spec.section][param.name]);
    }
  }
  for (const auto& extra : spec.extra_reads) {
    params[extra] = scene_params.at(extra);
    flatten_json(params[extra], extra, key_input.params);
  }
  return key_input;
}

std::string member_label(const Scene& scene) {
  json point = json::object();
  for (const auto& [path, value] : scene.point) point[path] = value;
  return canonical_json(point) + "#" + std::to_string(scene.replicate);
}

// Which group a scene belongs to for a group stage: its swept values
// outside `across`, and the stage's own parameters.
std::string group_of(const stages::StageSpec& spec, const Scene& scene) {
  const auto& across = spec.group.across;
  const bool everything = std::find(across.begin(), across.end(), "*") != across.end();
  json id = json::object();
  if (!everything) {
    for (const auto& [path, value] : scene.point) {
      if (std::find(across.begin(), across.end(), path) == across.end()) id[path] = value;
    }
  }
  id["#section"] = scene.params.at(spec.section);
  return canonical_json(id);
}

void add_group_nodes(const stages::Stage& stage, Plan& plan) {
  const auto& spec = stage.spec();
  std::map<std::string, std::vector<std::size_t>> groups;  // ordered: deterministic
  std::vector<std::string> order;
  for (const Scene& scene : plan.scenes) {
    const std::string id = group_of(spec, scene);
    if (!groups.count(id)) order.push_back(id);
    groups[id].push_back(scene.index);
  }
  for (const auto& id : order) {
    const auto& member_scenes = groups[id];
    const Scene& first = plan.scenes[member_scenes.front()];
    json params;
    KeyInput key_input = own_key_input(spec, first.params, params);
    PlanNode node;
    node.stage = spec.name;
    node.stage_version = spec.version;
    node.group = true;
    node.scenes = {first.index};
    std::string members_text;
    for (std::size_t index : member_scenes) {
      const Scene& scene = plan.scenes[index];
      PlanMember member;
      member.scene = index;
      member.label = member_label(scene);
      for (const auto& input : spec.inputs) {
        const std::string upstream = input.resolve(scene.params);
        const auto found = plan.scene_nodes[index].find(upstream);
        if (found == plan.scene_nodes[index].end()) {
          throw std::logic_error(spec.name + " needs " + upstream + ", which was not planned");
        }
        const std::string& key = plan.nodes[found->second].key;
        member.inputs.emplace_back(input.slot, key);
        node.inputs.emplace_back(input.slot, key);
        members_text += fmt::format("input {}@{} {}\n", input.slot, member.label, key);
      }
      node.members.push_back(std::move(member));
    }
    if (spec.uses_seed) {
      key_input.seed = derive_seed(first.seed, 0, spec.name, {{"#group", json(id)}});
    }
    node.key_text = key_text(key_input) + members_text;
    node.key = key_from_text(node.key_text);
    node.params = std::move(params);
    node.seed = key_input.seed;
    if (plan.node_by_key.count(node.key)) continue;  // an identical group elsewhere
    plan.node_by_key.emplace(node.key, plan.nodes.size());
    plan.scene_nodes[first.index][spec.name] = plan.nodes.size();
    plan.nodes.push_back(std::move(node));
  }
}

}  // namespace

std::string group_key_text_with_failures(const PlanNode& node, const std::vector<bool>& member_ok) {
  std::string text = node.key_text;
  for (std::size_t m = 0; m < node.members.size(); ++m) {
    if (!member_ok[m]) text += "failed " + node.members[m].label + "\n";
  }
  return text;
}

std::uint64_t derive_seed(std::uint64_t campaign_seed, int replicate, const std::string& stage,
                          const SweepPoint& reaching_values) {
  // 63 bits: the seed is stored in SQLite's signed 64-bit INTEGER.
  return store::hash64(fmt::format("ppipe-seed 1|{}|{}|{}|{}", campaign_seed, replicate, stage,
                                   point_text(reaching_values))) &
         0x7fffffffffffffffULL;
}

std::vector<Scene> expand_scenes(const Recipe& recipe) {
  std::vector<Scene> scenes;
  const auto points = sweep_points(recipe.sweep);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const json params = scene_parameters(recipe, points[p]);
    std::string label;
    for (const auto& [path, value] : points[p]) {
      label += fmt::format("{}={}, ", short_name(path),
                           value.is_string() ? value.get<std::string>() : canonical_json(value));
    }
    for (int r = 1; r <= recipe.sweep.replicates; ++r) {
      Scene scene;
      scene.index = scenes.size();
      scene.sweep_index = p;
      scene.replicate = r;
      scene.point = points[p];
      scene.point_digest = store::digest_hex(point_text(points[p]));
      scene.params = params;
      scene.seed = derive_seed(recipe.seed, r, "*", points[p]);
      scene.label = fmt::format("{}rep {}", label, r);
      scenes.push_back(std::move(scene));
    }
  }
  return scenes;
}

std::vector<const stages::Stage*> stages_needed(const std::vector<std::string>& outputs,
                                                const stages::StageRegistry& registry,
                                                const json& scene_params) {
  std::vector<const stages::Stage*> order;
  std::set<std::string> visited, in_progress;
  std::function<void(const stages::Stage*)> visit = [&](const stages::Stage* stage) {
    const std::string& name = stage->spec().name;
    if (visited.count(name)) return;
    if (!in_progress.insert(name).second) throw std::logic_error("stage cycle at " + name);
    for (const auto& input : stage->spec().inputs) {
      const std::string upstream_name = input.resolve(scene_params);
      const stages::Stage* upstream = registry.find(upstream_name);
      if (!upstream) throw std::logic_error(name + " needs unknown stage " + upstream_name);
      visit(upstream);
    }
    visited.insert(name);
    order.push_back(stage);
  };
  for (const auto& output : outputs) {
    const stages::Stage* provider = registry.provider_of(output);
    if (!provider) throw std::logic_error("no stage provides " + output);
    visit(provider);
  }
  return order;
}

Plan make_plan(const Recipe& recipe, const stages::StageRegistry& registry) {
  Plan plan;
  plan.scenes = expand_scenes(recipe);
  plan.scene_nodes.resize(plan.scenes.size());
  std::vector<const stages::Stage*> group_stages;
  for (const Scene& scene : plan.scenes) {
    // Read roots of each stage and all its ancestors, for the seed.
    std::map<std::string, std::vector<std::string>> reach;
    for (const stages::Stage* stage : stages_needed(recipe.outputs, registry, scene.params)) {
      const auto& spec = stage->spec();
      if (spec.group.enabled) {
        if (std::find(group_stages.begin(), group_stages.end(), stage) == group_stages.end()) {
          group_stages.push_back(stage);
        }
        continue;  // planned once per group, below
      }
      json params;
      KeyInput key_input = own_key_input(spec, scene.params, params);
      std::vector<std::string> roots = read_roots(spec);
      for (const auto& input : spec.inputs) {
        const std::string upstream = input.resolve(scene.params);
        const PlanNode& node = plan.nodes[plan.scene_nodes[scene.index].at(upstream)];
        key_input.inputs.emplace_back(input.slot, node.key);
        roots.insert(roots.end(), reach[upstream].begin(), reach[upstream].end());
      }
      reach[spec.name] = roots;
      if (spec.uses_seed) {
        SweepPoint reaching;
        for (const auto& [path, value] : scene.point) {
          for (const auto& root : roots) {
            if (path_under(path, root)) {
              reaching.emplace_back(path, value);
              break;
            }
          }
        }
        key_input.seed = derive_seed(recipe.seed, scene.replicate, spec.name, reaching);
      }

      const std::string text = key_text(key_input);
      const std::string key = key_from_text(text);
      auto found = plan.node_by_key.find(key);
      if (found == plan.node_by_key.end()) {
        PlanNode node;
        node.key = key;
        node.key_text = text;
        node.stage = spec.name;
        node.stage_version = spec.version;
        node.params = std::move(params);
        node.inputs = key_input.inputs;
        node.seed = key_input.seed;
        found = plan.node_by_key.emplace(key, plan.nodes.size()).first;
        plan.nodes.push_back(std::move(node));
      }
      plan.nodes[found->second].scenes.push_back(scene.index);
      plan.scene_nodes[scene.index][spec.name] = found->second;
    }
  }
  for (const stages::Stage* stage : group_stages) add_group_nodes(*stage, plan);
  return plan;
}

std::vector<bool> needed_nodes(const Plan& plan, const Recipe& recipe,
                               const stages::StageRegistry& registry,
                               const std::vector<bool>& present) {
  std::set<std::string> requested_stages;
  for (const auto& output : recipe.outputs) {
    requested_stages.insert(registry.provider_of(output)->spec().name);
  }
  std::vector<bool> needed(plan.nodes.size(), false);
  for (std::size_t n = plan.nodes.size(); n-- > 0;) {  // users come after their inputs
    if (requested_stages.count(plan.nodes[n].stage)) needed[n] = true;
    if (needed[n] && !present[n]) {
      for (const auto& [stage, key] : plan.nodes[n].inputs) needed[plan.node_by_key.at(key)] = true;
    }
  }
  return needed;
}

}  // namespace ppipe::pipeline
