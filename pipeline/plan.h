// The plan of a campaign: its scenes (sweep point x replicate) and the DAG
// of stage instances they need, each identified by its key. Stages that no
// requested output needs are left out; identical instances that several
// scenes share (same key) appear once. Pure computation: no I/O.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/recipe.h"
#include "stages/registry.h"

namespace ppipe::pipeline {

struct Scene {
  std::size_t index = 0;    // position in the campaign, 0-based
  std::size_t sweep_index = 0;
  int replicate = 1;        // 1-based
  SweepPoint point;
  std::string point_digest; // identifies the sweep point across recipe edits
  nlohmann::json params;    // effective parameters at this point
  std::uint64_t seed = 0;   // derived from campaign seed, point and replicate
  std::string label;        // "target_n=2000, rep 3"
};

// A member scene of a group node and the keys of its inputs.
struct PlanMember {
  std::size_t scene = 0;
  std::string label;  // canonical point and replicate, as in the key
  std::vector<std::pair<std::string, std::string>> inputs;  // slot -> upstream key
};

struct PlanNode {
  std::string key;
  std::string key_text;
  std::string stage;
  int stage_version = 0;
  nlohmann::json params;    // what the stage reads, as handed to it
  std::vector<std::pair<std::string, std::string>> inputs;  // input slot -> upstream key
  std::optional<std::uint64_t> seed;
  std::vector<std::size_t> scenes;  // indices of the scenes that use it
  // Group stages: one node per group; `scenes` holds its first member (the
  // scene its results are filed under), `members` all of them, and
  // `inputs` every member's inputs.
  bool group = false;
  std::vector<PlanMember> members;
};

// The key of a group node once some members have failed: the planned key
// text with one "failed <member>" line per failed member. A later run in
// which they succeed has the planned key again, so nothing stale is reused.
std::string group_key_text_with_failures(const PlanNode& node, const std::vector<bool>& member_ok);

struct Plan {
  std::vector<Scene> scenes;
  std::vector<PlanNode> nodes;  // topological: inputs before their users
  std::map<std::string, std::size_t> node_by_key;
  std::vector<std::map<std::string, std::size_t>> scene_nodes;  // per scene: stage -> node
};

std::vector<Scene> expand_scenes(const Recipe& recipe);

// The stages the outputs need for a scene with these parameters, each
// after its inputs.
std::vector<const stages::Stage*> stages_needed(const std::vector<std::string>& outputs,
                                                const stages::StageRegistry& registry,
                                                const nlohmann::json& scene_params);

Plan make_plan(const Recipe& recipe, const stages::StageRegistry& registry);

// Which nodes the recipe's outputs need, given which are `present` (valid
// in the store): the output stages, and the inputs of every needed node
// that is not present (a cached result does not need its inputs).
std::vector<bool> needed_nodes(const Plan& plan, const Recipe& recipe,
                               const stages::StageRegistry& registry,
                               const std::vector<bool>& present);

// A stage's seed: from the campaign seed, the replicate, the stage's name
// and only those swept values that reach the stage (its own parameters and
// its ancestors'). So adding replicates or sweep values never changes an
// existing key, and a sweep over an analysis parameter reuses one packing.
std::uint64_t derive_seed(std::uint64_t campaign_seed, int replicate, const std::string& stage,
                          const SweepPoint& reaching_values);

}  // namespace ppipe::pipeline
