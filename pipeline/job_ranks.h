// The MPI ranks of a job, decided by the orchestrator before the job is
// handed to an executor: the recipe's count, or for `auto` one from the
// scene's particle count (what the job's inputs report) and the limits
// (the executor's, execution.max_mpi_ranks). The count goes into the job's
// parameters in place of `auto`, so that the stage, the local executor's
// slots and the Slurm request all use the same number.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "stages/stage.h"

namespace ppipe::pipeline {

// The most particles any of these result folders reports (the n_total
// scalar of its result.json); 0 when none does.
double particles_of_inputs(const std::vector<std::filesystem::path>& result_folders);

// The ranks for a job of `spec` with the scene's `params` (the whole
// parameter object, the stage's section inside) at `particles`; 1 for a
// stage without MPI.
int job_ranks(const stages::StageSpec& spec, const nlohmann::json& params, double particles,
              int limit);

// `params` with the stage's ranks parameter set to `ranks` (unchanged for a
// stage without MPI). The ranks are not in the key, so this changes no key.
nlohmann::json params_with_ranks(const stages::StageSpec& spec, nlohmann::json params, int ranks);

}  // namespace ppipe::pipeline
