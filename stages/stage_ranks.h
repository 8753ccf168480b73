// How many MPI ranks a stage runs with. A recipe gives a count, or `auto`:
// one rank per `particles_per_rank` particles of the scene (the stage's
// CostModel, from measured speed-ups), at least one and at most a limit
// (the local executor's slots, the Slurm job size, execution.max_mpi_ranks).
// `auto` depends on N and the limit only, never on the machine's load, so
// that every run of a key under the same limit chooses the same count.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>

namespace ppipe::stages {

inline constexpr const char* kAutoRanks = "auto";
inline constexpr int kNoRankLimit = std::numeric_limits<int>::max();

// floor(particles / particles_per_rank), clamped to [1, limit]; 1 when
// particles_per_rank is not positive.
int auto_ranks(double particles, double particles_per_rank, int limit);

// An integer setting as it is (an explicit count is never capped: the
// recipe asked for it); "auto" as auto_ranks. Throws StageFailure for any
// other value.
int ranks_for(const nlohmann::json& setting, double particles, double particles_per_rank,
              int limit);

}  // namespace ppipe::stages
