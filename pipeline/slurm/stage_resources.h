// What a stage job asks Slurm for: cores (its MPI ranks), memory and a time
// limit, from the stage's own cost model (StageSpec::cost) and the recipe's
// rules (execution: safety factors, floors, per-stage overrides).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "pipeline/execution_settings.h"
#include "pipeline/executor.h"
#include "pipeline/slurm/slurm_client.h"
#include "stages/registry.h"

namespace ppipe::pipeline {

// Memory a job needs beyond its particles: the process, HDF5, LAMMPS's
// own tables (measured: 45 MB per LAMMPS stage at N = 10 000).
inline constexpr double kBaseMemoryMb = 256.0;
// Per particle through a stage, generously (as the recipe's memory check).
inline constexpr double kBytesPerParticleInJob = 2048.0;

// The request for a stage with these parameters at `particles` particles.
// Time: cost-model CPU seconds / cores x safety factor; memory: the base
// plus the particles x safety factor; each rounded up to its floor times a
// power of two, so that near-equal jobs ask alike and share an array.
ResourceRequest estimate_resources(const stages::StageSpec& spec, const nlohmann::json& params,
                                   double particles, const SlurmSettings& settings);

// The most particles any input of the job holds (the n_total its inputs
// reported), 0 when none says.
double particles_of_job(const std::filesystem::path& job_dir);

// estimate_resources for a prepared job folder (its job.json and inputs).
ResourceRequest resources_for_job(const Job& job, const stages::StageRegistry& registry,
                                  const SlurmSettings& settings);

}  // namespace ppipe::pipeline
