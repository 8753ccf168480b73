// The state of every stage instance of a campaign, for the recipe as it is
// now: what `ppipe status` prints. Read from the store (which objects
// exist) and the database (the last recorded attempt of each key); writes
// nothing.
//
// One count throughout: a stage instance is one node of the plan, i.e. one
// key. A stage that several scenes share (the same key), or a group stage
// over many scenes (one result filed under its first member), counts once;
// the per-stage counts add up to the number of instances.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/plan.h"
#include "pipeline/sqlite_connection.h"
#include "stages/registry.h"

namespace ppipe::pipeline {

// done: run by ppipe and stored; cached: found in the store; failed: an
// error; invalid: a physically invalid result; skipped: an input failed;
// pending: not (yet) attempted with this key, or interrupted.
enum class InstanceState { Done, Cached, Failed, Invalid, Skipped, Pending };
const char* instance_state_name(InstanceState state);

struct InstanceStatus {
  std::string stage;
  std::string key;
  InstanceState state = InstanceState::Pending;
  std::string error;             // the stored error of a failed, invalid or skipped attempt
  std::filesystem::path log;     // its worker log, if the staging folder still has one
};

struct SceneStatus {
  std::int64_t scene_id = -1;  // -1: not registered yet (the recipe gained it since the last run)
  const Scene* scene = nullptr;
  std::vector<std::size_t> instances;  // indices into CampaignState::instances, pipeline order
};

struct CampaignState {
  std::vector<InstanceStatus> instances;  // one per plan node, in plan order
  std::vector<SceneStatus> scenes;        // in campaign order
};

CampaignState campaign_state(const Plan& plan, const stages::StageRegistry& registry,
                             const std::string& campaign, SqliteConnection& database,
                             const std::filesystem::path& store_dir);

}  // namespace ppipe::pipeline
