#include "pipeline/stage_cost.h"

#include <algorithm>
#include <cstdlib>

namespace ppipe::pipeline {

void CostEstimator::add(const StageCost& cost) {
  if (!(cost.wall_seconds > 0)) return;  // an unmeasured run says nothing
  auto& [sum, count] = totals_[{cost.stage, cost.n}];
  sum += cost.wall_seconds;
  ++count;
}

std::optional<double> CostEstimator::estimate(const std::string& stage, std::int64_t n) const {
  const auto exact = totals_.find({stage, n});
  if (exact != totals_.end()) return exact->second.first / exact->second.second;
  std::optional<std::pair<std::int64_t, double>> nearest;  // size, mean
  for (auto it = totals_.lower_bound({stage, INT64_MIN});
       it != totals_.end() && it->first.first == stage; ++it) {
    const std::int64_t size = it->first.second;
    if (!nearest || std::llabs(size - n) < std::llabs(nearest->first - n)) {
      nearest = {size, it->second.first / it->second.second};
    }
  }
  if (!nearest) return std::nullopt;
  // A size of 0 (no target_n) cannot be scaled from or to.
  if (nearest->first <= 0 || n <= 0) return nearest->second;
  return nearest->second * static_cast<double>(n) / static_cast<double>(nearest->first);
}

std::optional<double> eta_seconds(const std::vector<RemainingStage>& remaining, std::size_t slots) {
  double work = 0.0;
  for (const auto& stage : remaining) {
    if (!stage.estimate_seconds) return std::nullopt;
    work += std::max(0.0, *stage.estimate_seconds - stage.running_seconds);
  }
  return work / static_cast<double>(std::max<std::size_t>(1, slots));
}

}  // namespace ppipe::pipeline
