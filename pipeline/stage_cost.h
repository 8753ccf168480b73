// How long a stage will take, from what stages of the same kind and size
// took before (stage_runs' wall seconds, and this run's finished stages),
// for the ETA of `ppipe run`. Size is the scene's sampling.target_n (0
// when the recipe gives none). Pure arithmetic: no I/O, no clock.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ppipe::pipeline {

struct StageCost {
  std::string stage;
  std::int64_t n = 0;
  double wall_seconds = 0.0;
};

class CostEstimator {
 public:
  void add(const StageCost& cost);

  // The mean wall time of finished stages of this kind at this size; with
  // none at this size, the mean at the nearest recorded size scaled by
  // n / that size (the stages cost about linearly in N); nothing when no
  // stage of this kind has finished.
  std::optional<double> estimate(const std::string& stage, std::int64_t n) const;

 private:
  // (stage, n) -> (sum of wall seconds, count)
  std::map<std::pair<std::string, std::int64_t>, std::pair<double, int>> totals_;
};

// A stage still to finish: its estimate, and how long it has run already
// (0 if it has not started).
struct RemainingStage {
  std::optional<double> estimate_seconds;
  double running_seconds = 0.0;
};

// Seconds until everything remaining is done with `slots` stages at a
// time: the remaining work (each estimate less what has run of it, at
// least 0) over the slots. Nothing when any estimate is unknown.
std::optional<double> eta_seconds(const std::vector<RemainingStage>& remaining, std::size_t slots);

}  // namespace ppipe::pipeline
