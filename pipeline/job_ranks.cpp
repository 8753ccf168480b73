#include "pipeline/job_ranks.h"

#include <algorithm>

#include "stages/stage_ranks.h"
#include "store/atomic_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::pipeline {

namespace {

bool has_ranks(const stages::StageSpec& spec, const json& params) {
  return !spec.cost.ranks_param.empty() && params.contains(spec.section) &&
         params[spec.section].contains(spec.cost.ranks_param);
}

}  // namespace

double particles_of_inputs(const std::vector<fs::path>& result_folders) {
  double most = 0.0;
  for (const fs::path& folder : result_folders) {
    try {
      const json result = json::parse(store::read_file(folder / "result.json"));
      for (const auto& scalar : result.value("scalars", json::array())) {
        if (scalar.value("name", "") == "n_total") most = std::max(most, scalar.value("value", 0.0));
      }
    } catch (const std::exception&) {
      // An input without a readable result counts as none.
    }
  }
  return most;
}

int job_ranks(const stages::StageSpec& spec, const json& params, double particles, int limit) {
  if (!has_ranks(spec, params)) return 1;
  return stages::ranks_for(params[spec.section][spec.cost.ranks_param], particles,
                           spec.cost.particles_per_rank, limit);
}

json params_with_ranks(const stages::StageSpec& spec, json params, int ranks) {
  if (has_ranks(spec, params)) params[spec.section][spec.cost.ranks_param] = ranks;
  return params;
}

}  // namespace ppipe::pipeline
