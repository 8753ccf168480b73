// What one run is asked to do beyond the recipe's outputs (`ppipe run
// --scene ID --until STAGE --force STAGE`), and which plan nodes that
// means. Pure computation on the plan: no I/O.
//
// - scenes: only what these scenes need. A group stage (over many scenes)
//   runs only when all its member scenes are selected; otherwise it is
//   left out, and `left_out` says so.
// - until: only the stages that STAGE needs, STAGE included, instead of
//   the recipe's outputs.
// - force: the nodes of that stage in the selected scenes, and every node
//   downstream of them, are computed again even if the store holds them.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "stages/registry.h"

namespace ppipe::pipeline {

struct RunTargets {
  std::set<std::size_t> scenes;  // scene indices into the plan; empty: every scene
  std::string until;             // a stage name; empty: the recipe's outputs
  std::string force;             // a stage name; empty: nothing forced
  bool any() const { return !scenes.empty() || !until.empty() || !force.empty(); }
};

struct TargetSelection {
  std::vector<bool> needed;  // what this run must have in the store at its end
  std::vector<bool> forced;  // recomputed although the store may hold them
  // One line per group node left out by --scene: "ensemble (phi0=0.05):
  // needs 3 scenes, 1 of them selected".
  std::vector<std::string> left_out;
};

// `present`: which nodes the store holds (valid). Throws
// std::invalid_argument (bad input) when `until` or `force` names a stage
// the selected scenes do not plan, or when nothing forced is needed.
TargetSelection select_targets(const Plan& plan, const Recipe& recipe,
                               const stages::StageRegistry& registry,
                               const std::vector<bool>& present, const RunTargets& targets);

}  // namespace ppipe::pipeline
