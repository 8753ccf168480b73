#include "pipeline/cli/scene_selection.h"

#include <fmt/format.h>

#include <map>
#include <stdexcept>

#include "pipeline/campaign_manifest.h"

namespace fs = std::filesystem;

namespace ppipe::cli {

std::set<std::size_t> scenes_by_id(const fs::path& store_dir, const std::string& campaign,
                                   const std::vector<pipeline::Scene>& scenes,
                                   const std::vector<std::int64_t>& ids) {
  std::set<std::size_t> selected;
  if (ids.empty()) return selected;
  const fs::path manifest = pipeline::campaign_manifest_file(store_dir, campaign);
  std::error_code error;
  if (!fs::exists(manifest, error)) {
    throw std::invalid_argument(fmt::format(
        "--scene: campaign '{}' has not run in {} yet, so its scenes have no ids; run it once "
        "(or `ppipe run --dry-run` to see its scenes)", campaign, store_dir.string()));
  }
  const pipeline::StoredCampaign stored = pipeline::read_campaign_manifest(manifest);
  std::map<std::pair<std::string, int>, std::int64_t> id_of;
  for (std::size_t s = 0; s < stored.plan.scenes.size(); ++s) {
    const auto& scene = stored.plan.scenes[s];
    id_of[{scene.point_digest, scene.replicate}] = stored.scene_ids[s];
  }
  std::map<std::int64_t, std::size_t> index_of;
  std::string known;
  for (const auto& scene : scenes) {
    const auto found = id_of.find({scene.point_digest, scene.replicate});
    if (found == id_of.end()) continue;  // a scene the recipe gained: no id until it runs
    index_of[found->second] = scene.index;
  }
  for (const auto& [id, index] : index_of) known += (known.empty() ? "" : ", ") + std::to_string(id);
  for (const std::int64_t id : ids) {
    const auto found = index_of.find(id);
    if (found == index_of.end()) {
      throw std::invalid_argument(fmt::format(
          "--scene {}: no such scene in campaign '{}' as the recipe is now (its scenes: {}; "
          "`ppipe status RECIPE --scenes` lists them)", id, campaign,
          known.empty() ? "none with an id yet" : known));
    }
    selected.insert(found->second);
  }
  return selected;
}

}  // namespace ppipe::cli
