#include "stages/stage_ranks.h"

#include <algorithm>
#include <cmath>

#include "stages/stage.h"

namespace ppipe::stages {

int auto_ranks(double particles, double particles_per_rank, int limit) {
  const int most = std::max(1, limit);
  if (!(particles_per_rank > 0.0) || !(particles > 0.0)) return 1;
  const double ranks = std::floor(particles / particles_per_rank);
  if (ranks >= most) return most;
  return std::max(1, static_cast<int>(ranks));
}

int ranks_for(const nlohmann::json& setting, double particles, double particles_per_rank,
              int limit) {
  if (setting.is_number_integer()) return std::max(1, setting.get<int>());
  if (setting.is_string() && setting.get<std::string>() == kAutoRanks) {
    return auto_ranks(particles, particles_per_rank, limit);
  }
  throw StageFailure("mpi_ranks must be a whole number or 'auto', not " + setting.dump());
}

}  // namespace ppipe::stages
