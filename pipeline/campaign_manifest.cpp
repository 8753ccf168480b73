#include "pipeline/campaign_manifest.h"

#include <algorithm>

#include "store/atomic_dir.h"
#include "store/digest.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::pipeline {

json campaign_manifest(const Recipe& recipe, const Plan& plan,
                       const std::vector<std::int64_t>& scene_ids,
                       const std::vector<bool>& node_recorded, const Provenance* provenance) {
  json scenes = json::array();
  for (const Scene& scene : plan.scenes) {
    json point = json::array();
    for (const auto& [path, value] : scene.point) point.push_back({path, value});
    scenes.push_back({{"scene_id", scene_ids[scene.index]},
                      {"point_digest", scene.point_digest},
                      {"sweep_index", scene.sweep_index},
                      {"replicate", scene.replicate},
                      {"seed", scene.seed},
                      {"label", scene.label},
                      {"point", point},
                      {"params", scene.params}});
  }
  json stages = json::array();
  for (std::size_t n = 0; n < plan.nodes.size(); ++n) {
    if (!node_recorded[n]) continue;
    const PlanNode& node = plan.nodes[n];
    stages.push_back({{"key", node.key},
                      {"stage", node.stage},
                      {"stage_version", node.stage_version},
                      {"key_text", node.key_text},
                      {"scenes", node.scenes}});
  }
  json manifest = {{"format", kCampaignManifestFormat},
                   {"campaign", recipe.campaign},
                   {"recipe_path", fs::absolute(recipe.file).string()},
                   {"recipe_digest", recipe.text_digest},
                   {"seed", recipe.seed},
                   {"scenes", scenes},
                   {"stages", stages}};
  if (provenance) manifest["provenance"] = provenance_json(*provenance);
  return manifest;
}

std::filesystem::path campaign_manifest_file(const std::filesystem::path& store_dir,
                                             const std::string& campaign) {
  // The campaign name is free text; the file name must not be.
  std::string file_name;
  for (char c : campaign) file_name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  file_name += '-';
  file_name += store::digest_hex(campaign).substr(0, 8);
  file_name += ".json";
  return store_dir / "campaigns" / file_name;
}

void write_campaign_manifest(const store::ContentStore& store, const std::string& campaign,
                             const json& manifest) {
  store::write_file_atomic(campaign_manifest_file(store.root(), campaign), manifest.dump(1));
}

void index_stored_object(const store::ContentStore& store, ResultsDatabase& database,
                         const PlanNode& node, const std::vector<std::int64_t>& scene_ids,
                         const json& components) {
  const json result = json::parse(store::read_file(store.object_dir(node.key) / "result.json"));
  RunInfo info;
  database.record_success(node, scene_ids, result, components, info, /*cache_hit=*/true);
}

std::vector<fs::path> campaign_manifest_files(const store::ContentStore& store) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(store.campaigns_dir())) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

StoredCampaign read_campaign_manifest(const fs::path& file) {
  try {
    const json manifest = json::parse(store::read_file(file));
    const int format = manifest.at("format").get<int>();
    if (format != kCampaignManifestFormat) {
      throw std::runtime_error("format " + std::to_string(format) + ", not " +
                               std::to_string(kCampaignManifestFormat));
    }
    StoredCampaign campaign;
    campaign.name = manifest.at("campaign").get<std::string>();
    campaign.recipe_path = manifest.at("recipe_path").get<std::string>();
    campaign.recipe_digest = manifest.at("recipe_digest").get<std::string>();
    campaign.seed = manifest.at("seed").get<std::uint64_t>();
    if (manifest.contains("provenance")) {
      campaign.provenance = provenance_from_json(manifest.at("provenance"));
    }
    Plan& plan = campaign.plan;
    for (const auto& s : manifest.at("scenes")) {
      Scene scene;
      scene.index = plan.scenes.size();
      scene.point_digest = s.at("point_digest").get<std::string>();
      scene.sweep_index = s.at("sweep_index").get<std::size_t>();
      scene.replicate = s.at("replicate").get<int>();
      scene.seed = s.at("seed").get<std::uint64_t>();
      scene.label = s.at("label").get<std::string>();
      for (const auto& pv : s.at("point")) {
        scene.point.emplace_back(pv.at(0).get<std::string>(), pv.at(1));
      }
      scene.params = s.at("params");
      campaign.scene_ids.push_back(s.at("scene_id").get<std::int64_t>());
      plan.scenes.push_back(std::move(scene));
    }
    for (const auto& n : manifest.at("stages")) {
      PlanNode node;
      node.key = n.at("key").get<std::string>();
      if (!store::is_key(node.key)) throw std::runtime_error("'" + node.key + "' is not a key");
      node.stage = n.at("stage").get<std::string>();
      node.stage_version = n.at("stage_version").get<int>();
      node.key_text = n.at("key_text").get<std::string>();
      node.scenes = n.at("scenes").get<std::vector<std::size_t>>();
      for (std::size_t scene : node.scenes) {
        if (scene >= plan.scenes.size()) throw std::runtime_error("a stage names a missing scene");
      }
      if (node.scenes.empty()) throw std::runtime_error("a stage names no scene");
      plan.nodes.push_back(std::move(node));
    }
    return campaign;
  } catch (const std::exception& e) {
    throw std::runtime_error("damaged campaign manifest " + file.string() + ": " + e.what());
  }
}

std::set<std::string> keys_named_by_manifests(const store::ContentStore& store) {
  std::set<std::string> keys;
  std::vector<fs::path> files = campaign_manifest_files(store);
  const fs::path retired = retired_manifests_dir(store.root());
  std::error_code error;
  if (fs::is_directory(retired, error)) {
    for (const auto& entry : fs::directory_iterator(retired)) {
      if (entry.path().extension() == ".json") files.push_back(entry.path());
    }
  }
  for (const fs::path& file : files) {
    for (const PlanNode& node : read_campaign_manifest(file).plan.nodes) keys.insert(node.key);
  }
  return keys;
}

fs::path retired_manifests_dir(const fs::path& store_dir) {
  return store_dir / "campaigns" / "retired";
}

std::size_t rebuild_database(store::ContentStore& store, ResultsDatabase& database,
                             std::vector<std::string>* problems) {
  std::size_t restored = 0;
  for (const fs::path& file : campaign_manifest_files(store)) {
    try {
      const StoredCampaign campaign = read_campaign_manifest(file);
      const Plan& plan = campaign.plan;
      std::vector<std::int64_t> scene_ids;
      database.register_campaign(campaign.name, campaign.recipe_path, campaign.recipe_digest,
                                 campaign.seed, plan.scenes, scene_ids, campaign.scene_ids);
      if (campaign.provenance) database.record_provenance(campaign.name, *campaign.provenance);
      std::vector<bool> in_store;
      for (const PlanNode& node : plan.nodes) {
        in_store.push_back(store.lookup(node.key) == store::LookupResult::Valid);
      }
      database.record_plan(plan, scene_ids, in_store);
      for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
        if (!in_store[i]) continue;
        const json& components = plan.scenes.at(plan.nodes[i].scenes.front()).params["components"];
        index_stored_object(store, database, plan.nodes[i], scene_ids, components);
      }
      ++restored;
    } catch (const std::exception& e) {
      // That campaign's index is missing until its manifest is repaired;
      // the caller says so, naming the file (e.what() does).
      if (problems) problems->push_back(e.what());
    }
  }
  return restored;
}

}  // namespace ppipe::pipeline
