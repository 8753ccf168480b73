#include "pipeline/dry_run.h"

#include <fmt/format.h>

#include "pipeline/plan.h"
#include "store/content_store.h"

namespace ppipe::pipeline {

DryRunReport dry_run(const Recipe& recipe, const stages::StageRegistry& registry,
                     const std::filesystem::path& store_dir, const RunTargets& targets) {
  const Plan plan = make_plan(recipe, registry);
  std::vector<bool> present(plan.nodes.size());
  for (std::size_t n = 0; n < plan.nodes.size(); ++n) {
    present[n] = store::holds_valid_object(store_dir, plan.nodes[n].key);
  }
  const TargetSelection selection = select_targets(plan, recipe, registry, present, targets);
  const std::vector<bool>& needed = selection.needed;
  DryRunReport report;
  report.left_out = selection.left_out;
  report.scenes = plan.scenes.size();
  for (std::size_t n = 0; n < plan.nodes.size(); ++n) {
    if (!needed[n]) continue;
    ++report.stages;
    if (present[n] && !selection.forced[n]) {
      ++report.cached;
      continue;
    }
    const PlanNode& node = plan.nodes[n];
    std::string line = fmt::format("{} ({})", node.stage, plan.scenes[node.scenes.front()].label);
    if (node.scenes.size() > 1) line += fmt::format(" +{} scenes", node.scenes.size() - 1);
    if (selection.forced[n]) {
      ++report.forced;
      line += present[n] ? " (forced)" : " (forced; not stored yet)";
    }
    report.to_run.push_back(std::move(line));
  }
  return report;
}

}  // namespace ppipe::pipeline
