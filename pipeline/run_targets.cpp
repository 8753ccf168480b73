#include "pipeline/run_targets.h"

#include <fmt/format.h>

#include <stdexcept>

namespace ppipe::pipeline {

namespace {

// Whether the node belongs to the selected scenes: a per-scene node when
// any scene that uses it is selected (a shared sample serves them all), a
// group node only when every member is.
bool in_selection(const PlanNode& node, const RunTargets& targets, std::size_t& selected_members) {
  if (targets.scenes.empty()) return true;
  if (!node.group) {
    for (std::size_t scene : node.scenes) {
      if (targets.scenes.count(scene)) return true;
    }
    return false;
  }
  selected_members = 0;
  for (const auto& member : node.members) selected_members += targets.scenes.count(member.scene);
  return selected_members == node.members.size();
}

std::string planned_stages(const Plan& plan) {
  std::vector<std::string> names;
  for (const auto& node : plan.nodes) {
    if (std::find(names.begin(), names.end(), node.stage) == names.end()) names.push_back(node.stage);
  }
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

TargetSelection select_targets(const Plan& plan, const Recipe& recipe,
                               const stages::StageRegistry& registry,
                               const std::vector<bool>& present, const RunTargets& targets) {
  const std::size_t count = plan.nodes.size();
  std::set<std::string> requested;
  if (targets.until.empty()) {
    for (const auto& output : recipe.outputs) {
      requested.insert(registry.provider_of(output)->spec().name);
    }
  } else {
    requested.insert(targets.until);
  }
  TargetSelection selection;
  selection.needed.assign(count, false);
  selection.forced.assign(count, false);
  std::vector<bool> selected(count, false);
  bool until_planned = targets.until.empty(), force_planned = targets.force.empty();
  for (std::size_t n = 0; n < count; ++n) {
    const PlanNode& node = plan.nodes[n];
    std::size_t members = 0;
    selected[n] = in_selection(node, targets, members);
    if (node.stage == targets.until) until_planned = true;
    if (node.group && !selected[n] && requested.count(node.stage)) {
      selection.left_out.push_back(fmt::format(
          "{} ({}): needs {} scenes, {} of them selected", node.stage,
          plan.scenes[node.scenes.front()].label, node.members.size(), members));
    }
    if (!selected[n]) continue;
    if (node.stage == targets.force) {
      selection.forced[n] = true;
      force_planned = true;
    }
    // Downstream of a forced node is forced: its input is being replaced.
    for (const auto& [slot, key] : node.inputs) {
      if (selection.forced[plan.node_by_key.at(key)]) selection.forced[n] = true;
    }
  }
  if (!until_planned) {
    throw std::invalid_argument(fmt::format(
        "--until {}: the campaign plans no stage {} (its outputs need: {})", targets.until,
        targets.until, planned_stages(plan)));
  }
  if (!force_planned) {
    throw std::invalid_argument(fmt::format(
        "--force {}: no stage {} in {} (planned: {})", targets.force, targets.force,
        targets.scenes.empty() ? "the campaign" : "the selected scenes", planned_stages(plan)));
  }
  // As needed_nodes (pipeline/plan.h), from the selected requested nodes,
  // with forced nodes counted as absent.
  for (std::size_t n = count; n-- > 0;) {
    const PlanNode& node = plan.nodes[n];
    if (selected[n] && requested.count(node.stage)) selection.needed[n] = true;
    const bool have = present[n] && !selection.forced[n];
    if (selection.needed[n] && !have) {
      for (const auto& [slot, key] : node.inputs) selection.needed[plan.node_by_key.at(key)] = true;
    }
  }
  bool forced_needed = targets.force.empty();
  for (std::size_t n = 0; n < count; ++n) {
    if (!selection.needed[n]) selection.forced[n] = false;
    if (selection.forced[n]) forced_needed = true;
  }
  if (!forced_needed) {
    throw std::invalid_argument(fmt::format(
        "--force {}: nothing this run makes needs {} (is it downstream of --until {}?)",
        targets.force, targets.force, targets.until.empty() ? "the outputs" : targets.until));
  }
  return selection;
}

}  // namespace ppipe::pipeline
