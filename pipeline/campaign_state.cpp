#include "pipeline/campaign_state.h"

#include <map>

#include "store/content_store.h"

namespace fs = std::filesystem;

namespace ppipe::pipeline {

const char* instance_state_name(InstanceState state) {
  switch (state) {
    case InstanceState::Done: return "done";
    case InstanceState::Cached: return "cached";
    case InstanceState::Failed: return "failed";
    case InstanceState::Invalid: return "invalid";
    case InstanceState::Skipped: return "skipped";
    case InstanceState::Pending: return "pending";
  }
  return "pending";
}

namespace {

struct Recorded {
  std::string status;
  std::string error;
};

// Where several scenes recorded an attempt of one key, the most telling
// record wins: a run over a cache hit, a failure over a skip.
int weight(const std::string& status) {
  if (status == "done") return 5;
  if (status == "invalid") return 4;
  if (status == "failed") return 3;
  if (status == "skipped") return 2;
  if (status == "cached") return 1;
  return 0;
}

}  // namespace

CampaignState campaign_state(const Plan& plan, const stages::StageRegistry& registry,
                             const std::string& campaign, SqliteConnection& database,
                             const fs::path& store_dir) {
  std::map<std::string, Recorded> by_key;
  auto runs = database.prepare(
      "SELECT r.key, r.status, COALESCE(r.error, '') FROM stage_runs r "
      "JOIN scenes s ON s.scene_id = r.scene_id JOIN campaigns c ON c.campaign_id = s.campaign_id "
      "WHERE c.name = ?1 ORDER BY r.scene_id");
  runs.bind(1, campaign);
  while (runs.step()) {
    Recorded record{runs.column_text(1), runs.column_text(2)};
    auto [it, inserted] = by_key.emplace(runs.column_text(0), record);
    if (!inserted && weight(record.status) > weight(it->second.status)) it->second = record;
  }

  CampaignState state;
  for (const auto& node : plan.nodes) {
    InstanceStatus instance;
    instance.stage = node.stage;
    instance.key = node.key;
    const auto found = by_key.find(node.key);
    const std::string status = found == by_key.end() ? "" : found->second.status;
    std::error_code ec;
    if (fs::exists(store::ContentStore::object_dir(store_dir, node.key), ec)) {
      instance.state = status == "done" ? InstanceState::Done : InstanceState::Cached;
    } else if (status == "failed" || status == "invalid" || status == "skipped") {
      instance.state = status == "failed"    ? InstanceState::Failed
                       : status == "invalid" ? InstanceState::Invalid
                                             : InstanceState::Skipped;
      instance.error = found->second.error;
      // The worker writes its log in the staging folder, which a failed
      // attempt leaves in place (gc discards it once no campaign needs the key).
      const fs::path log = store_dir / "staging" / node.key / "worker.log";
      if (fs::is_regular_file(log, ec)) instance.log = log;
    }
    state.instances.push_back(std::move(instance));
  }

  auto scene_id_of = database.prepare(
      "SELECT s.scene_id FROM scenes s JOIN campaigns c ON c.campaign_id = s.campaign_id "
      "WHERE c.name = ?1 AND s.point_digest = ?2 AND s.replicate = ?3");
  for (const auto& scene : plan.scenes) {
    SceneStatus row;
    row.scene = &scene;
    scene_id_of.reset();
    scene_id_of.bind(1, campaign).bind(2, scene.point_digest)
        .bind(3, static_cast<std::int64_t>(scene.replicate));
    if (scene_id_of.step()) row.scene_id = scene_id_of.column_int(0);
    for (const auto* stage : registry.all()) {
      const auto it = plan.scene_nodes[scene.index].find(stage->spec().name);
      if (it != plan.scene_nodes[scene.index].end()) row.instances.push_back(it->second);
    }
    state.scenes.push_back(std::move(row));
  }
  return state;
}

}  // namespace ppipe::pipeline
