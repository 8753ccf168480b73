#include "pipeline/campaign_owner.h"

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <stdexcept>
#include <system_error>

#include "pipeline/campaign_manifest.h"

namespace ppipe::pipeline {

namespace fs = std::filesystem;

std::optional<std::string> campaign_recipe_path(const fs::path& store_dir,
                                                const std::string& name) {
  const fs::path file = campaign_manifest_file(store_dir, name);
  std::error_code error;
  if (!fs::exists(file, error)) return std::nullopt;
  return read_campaign_manifest(file).recipe_path;
}

namespace {

// Two spellings of one file are one recipe (a symlink, `./`, a relative
// path given at another time).
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  const bool equivalent = fs::equivalent(a, b, error);
  if (!error) return equivalent;
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

}  // namespace

void check_campaign_owner(const fs::path& store_dir, const std::string& name,
                          const fs::path& recipe_path, bool replace) {
  const auto owner = campaign_recipe_path(store_dir, name);
  if (!owner || replace || same_file(*owner, recipe_path)) return;
  throw std::invalid_argument(fmt::format(
      "campaign '{}' in {} belongs to the recipe {}, not to {}: give this recipe a campaign "
      "name of its own (campaign: in {}), or run it with --replace to make it the campaign's "
      "recipe (the other recipe's scenes stay in the database, inactive, and gc keeps their "
      "results)",
      name, store_dir.string(), *owner, recipe_path.string(), recipe_path.filename().string()));
}

std::optional<fs::path> retire_other_owner(const fs::path& store_dir, const std::string& name,
                                           const fs::path& recipe_path) {
  const auto owner = campaign_recipe_path(store_dir, name);
  if (!owner || same_file(*owner, recipe_path)) return std::nullopt;
  const fs::path manifest = campaign_manifest_file(store_dir, name);
  const fs::path folder = retired_manifests_dir(store_dir);
  fs::create_directories(folder);
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  fs::path retired = folder / (manifest.stem().string() + "." + stamp + ".json");
  for (int n = 2; fs::exists(retired); ++n) {
    retired = folder / fmt::format("{}.{}-{}.json", manifest.stem().string(), stamp, n);
  }
  fs::rename(manifest, retired);  // one folder tree, one file system: atomic
  return retired;
}

}  // namespace ppipe::pipeline
