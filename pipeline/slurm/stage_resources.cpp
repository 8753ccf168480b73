#include "pipeline/slurm/stage_resources.h"

#include <algorithm>
#include <cmath>

#include "store/atomic_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::pipeline {

namespace {

// The smallest floor x 2^k that is at least `needed`.
int floor_times_power_of_two(double needed, int floor) {
  double value = std::max(floor, 1);
  while (value < needed && value < 1e9) value *= 2.0;
  return static_cast<int>(value);
}

}  // namespace

ResourceRequest estimate_resources(const stages::StageSpec& spec, const json& params,
                                   double particles, const SlurmSettings& settings) {
  ResourceRequest request;
  if (!spec.cost.ranks_param.empty() && params.contains(spec.cost.ranks_param) &&
      params[spec.cost.ranks_param].is_number_integer()) {
    request.cpus = std::max(1, params[spec.cost.ranks_param].get<int>());
  }
  const double cpu_seconds = spec.cost.cpu_seconds ? spec.cost.cpu_seconds(particles) : 0.0;
  const double minutes = cpu_seconds / request.cpus * settings.time_safety_factor / 60.0;
  request.time_minutes = floor_times_power_of_two(minutes, settings.min_time_minutes);
  const double memory_mb =
      (kBaseMemoryMb + particles * kBytesPerParticleInJob / 1e6) * settings.memory_safety_factor;
  request.memory_mb = floor_times_power_of_two(memory_mb, settings.min_memory_mb);

  const auto override = settings.stages.find(spec.name);
  if (override != settings.stages.end()) {
    if (override->second.cpus) request.cpus = *override->second.cpus;
    if (override->second.memory_mb) request.memory_mb = *override->second.memory_mb;
    if (override->second.time_minutes) request.time_minutes = *override->second.time_minutes;
  }
  return request;
}

double particles_of_job(const fs::path& job_dir) {
  double most = 0.0;
  try {
    const json job = json::parse(store::read_file(job_dir / "job.json"));
    for (const auto& [slot, folder] : job.value("inputs", json::object()).items()) {
      const json result =
          json::parse(store::read_file(fs::path(folder.get<std::string>()) / "result.json"));
      for (const auto& scalar : result.value("scalars", json::array())) {
        if (scalar.value("name", "") == "n_total") most = std::max(most, scalar.value("value", 0.0));
      }
    }
  } catch (const std::exception&) {
    // An input without a readable result: the floor applies.
  }
  return most;
}

ResourceRequest resources_for_job(const Job& job, const stages::StageRegistry& registry,
                                  const SlurmSettings& settings) {
  const stages::Stage* stage = registry.find(job.stage);
  if (!stage) return estimate_resources({}, json::object(), 0.0, settings);
  json params = json::object();
  try {
    params = json::parse(store::read_file(job.job_dir / "job.json")).value("params", json::object());
  } catch (const std::exception&) {
  }
  const std::string& section = stage->spec().section;
  const json section_params = params.contains(section) ? params[section] : params;
  return estimate_resources(stage->spec(), section_params, particles_of_job(job.job_dir), settings);
}

}  // namespace ppipe::pipeline
