// A campaign's manifest (store/campaigns/<name>.json): its scenes with
// their database ids and the object every (scene, stage) uses. It is what
// makes the database rebuildable from the store alone.
//
// Format 1: {"format": 1, "campaign", "recipe_path", "recipe_digest" (of the
//   effective recipe), "provenance" (pipeline/provenance.h: the build, the
//   host, the command line, the recipe's text, its --set overrides and the
//   effective recipe; absent in manifests written before it was added), "seed", "scenes": [{"scene_id", "point_digest", "sweep_index",
//   "replicate", "seed", "label", "point": [[path, value]...], "params"}],
//   "stages": [{"key", "stage", "stage_version", "key_text", "scenes": [scene index...]}]}
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pipeline/plan.h"
#include "pipeline/provenance.h"
#include "pipeline/results_database.h"
#include "store/content_store.h"

namespace ppipe::pipeline {

inline constexpr int kCampaignManifestFormat = 1;

nlohmann::json campaign_manifest(const Recipe& recipe, const Plan& plan,
                                 const std::vector<std::int64_t>& scene_ids,
                                 const std::vector<bool>& node_recorded,
                                 const Provenance* provenance = nullptr);

void write_campaign_manifest(const store::ContentStore& store, const std::string& campaign,
                             const nlohmann::json& manifest);

// Where the manifest of `campaign` lives in the store at store_dir.
std::filesystem::path campaign_manifest_file(const std::filesystem::path& store_dir,
                                             const std::string& campaign);

// A campaign as its manifest describes it.
struct StoredCampaign {
  std::string name;
  std::string recipe_path;
  std::string recipe_digest;
  std::uint64_t seed = 0;
  std::optional<Provenance> provenance;  // absent in older manifests
  Plan plan;  // scenes and the recorded nodes (key, stage, version, key text, scenes)
  std::vector<std::int64_t> scene_ids;
};

// The manifest files of the store (campaigns/*.json), in name order.
std::vector<std::filesystem::path> campaign_manifest_files(const store::ContentStore& store);

// Reads one manifest. Throws std::runtime_error("damaged campaign manifest
// FILE: what is wrong") if it cannot be read, is not JSON, is of another
// format or lacks a field.
StoredCampaign read_campaign_manifest(const std::filesystem::path& file);

// Where `run --replace` moves the manifest of the recipe it takes a campaign
// name from: the keys of a retired manifest stay referenced (gc keeps them)
// until the file is deleted; a rebuild of the database does not read them.
std::filesystem::path retired_manifests_dir(const std::filesystem::path& store_dir);

// Every key any manifest names, retired ones included. Throws (as
// read_campaign_manifest) on the first damaged manifest: what a damaged
// manifest references is unknown, so nothing may be taken as unreferenced.
std::set<std::string> keys_named_by_manifests(const store::ContentStore& store);

// Rebuilds the index from every campaign manifest and the objects they
// name. A damaged manifest does not stop the rebuild of the others: its
// campaign is left out, and one line naming the file and what is wrong is
// added to `problems`. Corrupt objects are left out (and quarantined).
// Returns the number of campaigns restored.
std::size_t rebuild_database(store::ContentStore& store, ResultsDatabase& database,
                             std::vector<std::string>* problems = nullptr);

// Records an object that is in the store (its result.json) for the scenes
// that use it, as a cache hit.
void index_stored_object(const store::ContentStore& store, ResultsDatabase& database,
                         const PlanNode& node, const std::vector<std::int64_t>& scene_ids,
                         const nlohmann::json& components);

}  // namespace ppipe::pipeline
