// Where and how a campaign's stages run: the recipe's `execution:` section
// and `ppipe run --executor`. None of it enters a key: the same stage gives
// the same result on this machine and on a cluster, so moving a campaign
// between them recomputes nothing. docs/recipes.md lists the fields.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pipeline/source_location.h"

namespace ppipe::pipeline {

enum class ExecutorKind { Local, Slurm };

// What one stage asks of Slurm instead of its cost model's estimate.
struct StageResourceOverride {
  std::optional<int> cpus;
  std::optional<int> memory_mb;
  std::optional<int> time_minutes;
};

struct SlurmSettings {
  std::string partition;  // empty: the cluster's default
  std::string account;
  std::string qos;
  std::vector<std::string> sbatch_options;  // passed as they are, one argument each
  std::size_t max_jobs_in_flight = 1000;
  double poll_seconds = 30.0;
  int retries = 3;  // resubmissions of a stage after an infrastructure failure
  // The estimate from the stage's cost model is multiplied by the factor
  // and never goes below the floor; both are rounded up to a power of two
  // (minutes, MB), so that similar stages ask alike and share one array.
  double time_safety_factor = 3.0;
  int min_time_minutes = 10;
  double memory_safety_factor = 2.0;
  int min_memory_mb = 1024;
  std::map<std::string, StageResourceOverride> stages;  // by stage name
};

// The default of execution.max_mpi_ranks: what `mpi_ranks: auto` may
// choose at most (N = 16 000 and more), so that a large scene asks a
// cluster for one ordinary node's share rather than for a wait in the queue.
inline constexpr int kDefaultMaxMpiRanks = 16;

struct ExecutionSettings {
  ExecutorKind executor = ExecutorKind::Local;
  SourceLocation executor_location;  // line 0 when not given
  SlurmSettings slurm;
  // Both executors: the most ranks `mpi_ranks: auto` chooses, and how the
  // LAMMPS driver's ranks are started (auto, mpirun or srun;
  // stages/lammps/mpi_launch.h). Empty launcher: not given in the recipe.
  int max_mpi_ranks = kDefaultMaxMpiRanks;
  std::string mpi_launcher;
};

// The settings of the recipe's `execution:` section (absent: the defaults).
// Throws RecipeError at the offending key or value: unknown keys (with the
// nearest valid one), wrong types, out-of-range values, unknown stages,
// sbatch options that ppipe sets itself.
ExecutionSettings load_execution_settings(const YAML::Node& section, const std::string& file,
                                          const std::vector<std::string>& stage_names);

// "local" or "slurm"; nothing for any other name.
std::optional<ExecutorKind> executor_kind_from_name(const std::string& name);

}  // namespace ppipe::pipeline
