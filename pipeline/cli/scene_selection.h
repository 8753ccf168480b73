// `--scene ID` for `ppipe run`: scene ids (scenes.scene_id, as `ppipe
// status --scenes` lists them) to the scenes of the plan, read from the
// campaign's manifest, so nothing is written before they are known good.
#pragma once

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "pipeline/plan.h"

namespace ppipe::cli {

// The plan indices of the scenes `ids` name. Throws std::invalid_argument
// (exit 2) for an id that is not a scene of the recipe as it is now, or
// when the campaign has never run (it has no scene ids yet).
std::set<std::size_t> scenes_by_id(const std::filesystem::path& store_dir,
                                   const std::string& campaign,
                                   const std::vector<pipeline::Scene>& scenes,
                                   const std::vector<std::int64_t>& ids);

}  // namespace ppipe::cli
