#include "pipeline/execution_settings.h"

#include <fmt/format.h>

#include <algorithm>

#include "pipeline/recipe.h"
#include "pipeline/recipe_values.h"
#include "stages/lammps/mpi_launch.h"

namespace ppipe::pipeline {

using stages::ParamSpec;
using stages::ParamType;

namespace {

const std::vector<std::string> kExecutionKeys = {
    "executor",           "partition",        "account",         "qos",
    "sbatch_options",     "max_jobs_in_flight", "poll_seconds",  "retries",
    "time_safety_factor", "min_time_minutes", "memory_safety_factor", "min_memory_mb",
    "stages",             "max_mpi_ranks",    "mpi_launcher"};
const std::vector<std::string> kStageOverrideKeys = {"cpus", "memory_mb", "time_minutes"};

// What ppipe itself passes to sbatch for every array: an option given
// again would silently undo the job array, its logs or its bookkeeping.
const std::vector<std::string> kOptionsOwnedByPpipe = {
    "--array", "-a", "--output", "-o", "--error", "-e", "--job-name", "-J", "--parsable",
    "--wrap", "--requeue", "--no-requeue", "--chdir", "-D", "--export"};

// A Slurm name (partition, account, qos) travels as one argument; a comma
// would make it a list, a control character would break squeue's lines.
void check_slurm_name(const std::string& value, const std::string& key,
                      const SourceLocation& where) {
  const bool bad = value.empty() || std::any_of(value.begin(), value.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u <= 0x20 || u == 0x7f || c == ',';
  });
  if (bad) {
    throw RecipeError(where, fmt::format("execution.{} must be one Slurm name, without spaces, "
                                         "commas or control characters", key));
  }
}

class ExecutionLoader {
 public:
  ExecutionLoader(const std::string& file, const std::vector<std::string>& stage_names)
      : file_(file), stage_names_(stage_names) {}

  ExecutionSettings load(const YAML::Node& node) {
    ExecutionSettings settings;
    if (!node || node.IsNull()) return settings;
    if (!node.IsMap()) throw RecipeError(at(node), "'execution' must be a mapping");
    check_keys(node, kExecutionKeys, "'execution'");
    SlurmSettings& slurm = settings.slurm;
    if (const YAML::Node value = node["executor"]) {
      ParamSpec spec{.name = "executor", .type = ParamType::String, .default_value = "local"};
      spec.choices = {"local", "slurm"};
      settings.executor =
          *executor_kind_from_name(
          convert_value(value, spec, "execution.executor", file_).get<std::string>());
      settings.executor_location = at(value);
    }
    const std::pair<const char*, std::string*> names[] = {
        {"partition", &slurm.partition}, {"account", &slurm.account}, {"qos", &slurm.qos}};
    for (const auto& [key, target] : names) {
      const YAML::Node value = node[key];
      if (!value) continue;
      const ParamSpec spec{.name = key, .type = ParamType::String, .default_value = ""};
      *target =
          convert_value(value, spec, std::string("execution.") + key, file_).get<std::string>();
      check_slurm_name(*target, key, at(value));
    }
    if (const YAML::Node list = node["sbatch_options"]) load_sbatch_options(list, slurm);
    slurm.max_jobs_in_flight = integer(node, "max_jobs_in_flight", 1, 1000000,
                                       static_cast<int>(slurm.max_jobs_in_flight));
    slurm.poll_seconds = number(node, "poll_seconds", 0.1, 3600.0, slurm.poll_seconds);
    slurm.retries = integer(node, "retries", 0, 100, slurm.retries);
    slurm.time_safety_factor = number(node, "time_safety_factor", 1.0, 1000.0,
                                      slurm.time_safety_factor);
    slurm.min_time_minutes = integer(node, "min_time_minutes", 1, 525600, slurm.min_time_minutes);
    slurm.memory_safety_factor = number(node, "memory_safety_factor", 1.0, 1000.0,
                                        slurm.memory_safety_factor);
    slurm.min_memory_mb = integer(node, "min_memory_mb", 1, 100000000, slurm.min_memory_mb);
    if (const YAML::Node stages = node["stages"]) load_stage_overrides(stages, slurm);
    settings.max_mpi_ranks = integer(node, "max_mpi_ranks", 1, 4096, settings.max_mpi_ranks);
    if (const YAML::Node value = node["mpi_launcher"]) {
      ParamSpec spec{.name = "mpi_launcher", .type = ParamType::String, .default_value = "auto"};
      spec.choices = lammps::mpi_launcher_settings();
      settings.mpi_launcher =
          convert_value(value, spec, "execution.mpi_launcher", file_).get<std::string>();
    }
    return settings;
  }

 private:
  SourceLocation at(const YAML::Node& node) const { return location_of(node, file_); }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                  const std::string& context) const {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      throw RecipeError(at(it->first), fmt::format("unknown key '{}' in {}{}", key, context,
                                                   nearest_key_hint(key, allowed)));
    }
  }

  int integer(const YAML::Node& map, const std::string& key, int min, int max, int fallback,
              const std::string& prefix = "execution.") const {
    const YAML::Node value = map[key];
    if (!value) return fallback;
    ParamSpec spec{.name = key,
                   .type = ParamType::Int,
                   .default_value = fallback,
                   .min = static_cast<double>(min)};
    spec.max = max;
    return convert_value(value, spec, prefix + key, file_).get<int>();
  }

  double number(const YAML::Node& map, const std::string& key, double min, double max,
                double fallback) const {
    const YAML::Node value = map[key];
    if (!value) return fallback;
    ParamSpec spec{.name = key, .type = ParamType::Float, .default_value = fallback, .min = min};
    spec.max = max;
    return convert_value(value, spec, "execution." + key, file_).get<double>();
  }

  void load_sbatch_options(const YAML::Node& list, SlurmSettings& slurm) const {
    if (!list.IsSequence()) {
      throw RecipeError(at(list), "execution.sbatch_options must be a list of options, one "
                                  "argument each (e.g. [\"--constraint=avx2\"])");
    }
    const ParamSpec spec{.name = "sbatch_options", .type = ParamType::String, .default_value = ""};
    for (const YAML::Node& item : list) {
      const std::string option =
          convert_value(item, spec, "execution.sbatch_options", file_).get<std::string>();
      if (option.size() < 2 || option[0] != '-') {
        throw RecipeError(at(item), fmt::format("'{}' is not an sbatch option (options start "
                                                "with '-', one argument each)", option));
      }
      const std::string name = option.substr(0, option.find('='));
      if (std::find(kOptionsOwnedByPpipe.begin(), kOptionsOwnedByPpipe.end(), name) !=
          kOptionsOwnedByPpipe.end()) {
        throw RecipeError(at(item), fmt::format("ppipe sets {} itself (job arrays, logs and "
                                                "retries depend on it)", name));
      }
      for (const char* ours : {"--partition", "-p", "--account", "-A", "--qos", "-q",
                               "--time", "-t", "--mem", "--cpus-per-task", "-c"}) {
        if (name == ours) {
          throw RecipeError(at(item), fmt::format("set {} with the execution section's own keys "
                                                  "(partition, account, qos, stages)", name));
        }
      }
      slurm.sbatch_options.push_back(option);
    }
  }

  void load_stage_overrides(const YAML::Node& map, SlurmSettings& slurm) const {
    if (!map.IsMap()) throw RecipeError(at(map), "execution.stages must be a mapping by stage");
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string stage = it->first.Scalar();
      if (std::find(stage_names_.begin(), stage_names_.end(), stage) == stage_names_.end()) {
        throw RecipeError(at(it->first), fmt::format("unknown stage '{}' in execution.stages{}",
                                                     stage, nearest_key_hint(stage, stage_names_)));
      }
      const YAML::Node entry = it->second;
      if (!entry.IsMap()) {
        throw RecipeError(at(entry), fmt::format("execution.stages.{} must be a mapping "
                                                 "(cpus, memory_mb, time_minutes)", stage));
      }
      check_keys(entry, kStageOverrideKeys, "execution.stages." + stage);
      const std::string prefix = "execution.stages." + stage + ".";
      StageResourceOverride& override = slurm.stages[stage];
      if (entry["cpus"]) override.cpus = integer(entry, "cpus", 1, 100000, 1, prefix);
      if (entry["memory_mb"]) {
        override.memory_mb = integer(entry, "memory_mb", 1, 100000000, 1, prefix);
      }
      if (entry["time_minutes"]) {
        override.time_minutes = integer(entry, "time_minutes", 1, 525600, 1, prefix);
      }
    }
  }

  std::string file_;
  const std::vector<std::string>& stage_names_;
};

}  // namespace

std::optional<ExecutorKind> executor_kind_from_name(const std::string& name) {
  if (name == "local") return ExecutorKind::Local;
  if (name == "slurm") return ExecutorKind::Slurm;
  return std::nullopt;
}

ExecutionSettings load_execution_settings(const YAML::Node& section, const std::string& file,
                                          const std::vector<std::string>& stage_names) {
  return ExecutionLoader(file, stage_names).load(section);
}

}  // namespace ppipe::pipeline
