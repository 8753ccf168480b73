#include "pipeline/slurm/stage_resources.h"

#include <algorithm>
#include <cmath>

#include "pipeline/job_ranks.h"
#include "stages/stage_ranks.h"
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
  const auto override = settings.stages.find(spec.name);
  const bool overridden = override != settings.stages.end();
  const bool mpi = !spec.cost.ranks_param.empty() && params.contains(spec.cost.ranks_param);
  if (mpi) {
    // The orchestrator has put the count in place of `auto` in job.json;
    // an unresolved `auto` (a request made before) is capped alike.
    const int limit = overridden && override->second.cpus ? *override->second.cpus
                                                          : kDefaultMaxMpiRanks;
    request.tasks = stages::ranks_for(params[spec.cost.ranks_param], particles,
                                      spec.cost.particles_per_rank, limit);
  }
  const double cpu_seconds = spec.cost.cpu_seconds ? spec.cost.cpu_seconds(particles) : 0.0;
  const double minutes =
      cpu_seconds / (request.tasks * request.cpus) * settings.time_safety_factor / 60.0;
  request.time_minutes = floor_times_power_of_two(minutes, settings.min_time_minutes);
  const double memory_mb =
      (kBaseMemoryMb + particles * kBytesPerParticleInJob / 1e6) * settings.memory_safety_factor;
  request.memory_mb = floor_times_power_of_two(memory_mb, settings.min_memory_mb);

  if (overridden) {
    // For an MPI stage the job size is its rank count, chosen above.
    if (override->second.cpus && !mpi) request.cpus = *override->second.cpus;
    if (override->second.memory_mb) request.memory_mb = *override->second.memory_mb;
    if (override->second.time_minutes) request.time_minutes = *override->second.time_minutes;
  }
  return request;
}

double particles_of_job(const fs::path& job_dir) {
  std::vector<fs::path> folders;
  try {
    const json job = json::parse(store::read_file(job_dir / "job.json"));
    for (const auto& [slot, folder] : job.value("inputs", json::object()).items()) {
      folders.emplace_back(folder.get<std::string>());
    }
  } catch (const std::exception&) {
    // No readable job file: the floor applies.
  }
  return particles_of_inputs(folders);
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
