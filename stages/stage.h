// The stage contract. A stage is one small class with a registered name and
// an integer version. It declares the recipe parameters it reads, the
// upstream stages whose outputs it takes and the output names it provides;
// it gets its parameters, its inputs' folders and a private output folder,
// and returns its scalar results. It knows nothing of the store, the
// database, the scheduler or the terminal.
//
// Bump `version` in the same change that alters what a stage computes:
// the version is part of every key, so old results are then recomputed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "store/hdf5_artifact.h"

namespace ppipe::stages {

enum class ParamType { Float, Int, String, Bool };

// One recipe parameter in a stage's section, with its default and range.
// Written with designated initializers, a row per parameter as in
// docs/recipe-parameters.md: {.name = "pressure", .type = ParamType::Float,
// .default_value = 1e-6, .min = 0.0, .min_inclusive = false, .unit = "lj
// pressure", .doc = "..."}. Every member has a default (`{}` included), so
// a row names only what differs.
struct ParamSpec {
  std::string name{};
  ParamType type = ParamType::Float;
  nlohmann::json default_value{};  // null: the parameter is optional and may be absent
  std::optional<double> min{};
  bool min_inclusive = true;
  std::optional<double> max{};
  bool max_inclusive = true;
  std::vector<std::string> choices{};  // allowed strings, for ParamType::String
  // Words a number parameter also takes in place of a number (`mpi_ranks:
  // auto`); the value is then that string. Empty: numbers only.
  std::vector<std::string> words{};
  std::string unit{};
  std::string doc{};
  // false for settings that only shape output (log verbosity, dump
  // interval): they are kept out of the key, so changing them re-runs nothing.
  bool affects_result = true;
};

// An upstream result a stage takes. Usually a fixed stage; `choose` picks
// the stage from the scene's parameters instead (the analysis takes the
// packing of `adhere`, or of `compress` when adhesion is switched off).
// The stage reads it as context.input(slot).
struct StageInput {
  std::string slot;
  std::string stage;  // fixed upstream stage; empty when `choose` is set
  std::function<std::string(const nlohmann::json& scene_params)> choose;
  // Every stage `choose` may return, so plans and docs know the graph.
  std::vector<std::string> candidates;

  StageInput(std::string fixed_stage)  // NOLINT: a plain name is a fixed input
      : slot(fixed_stage), stage(std::move(fixed_stage)) {}
  StageInput(const char* fixed_stage) : StageInput(std::string(fixed_stage)) {}
  StageInput(std::string slot_name, std::vector<std::string> choices,
             std::function<std::string(const nlohmann::json&)> chooser)
      : slot(std::move(slot_name)), choose(std::move(chooser)), candidates(std::move(choices)) {}

  // The upstream stage for a scene with these parameters.
  std::string resolve(const nlohmann::json& scene_params) const {
    return choose ? choose(scene_params) : stage;
  }
};

// A table of per-component, per-pair or per-bin numbers a stage reports.
// The database gets a table object_<name>(key, columns...) and a view
// <name>(scene_id, campaign_id, stage, columns...) for queries. Columns are
// part of the public interface: docs/database.md lists them.
struct ColumnSpec {
  enum class Type { Real, Integer, Text };
  std::string name;
  Type type = Type::Real;
  std::string unit;
  std::string doc;
};

struct TableSpec {
  std::string name;
  std::vector<ColumnSpec> columns;
  std::string doc;
};

// A group stage (ensemble statistics, a fit over a campaign) runs once per
// group of scenes and takes the results of every member scene. Scenes
// belong to one group when they agree on every swept value except the
// replicate and the paths in `across` ("*": every swept path, so the whole
// campaign is one group), and on the stage's own parameters. Members whose
// inputs failed are passed with ok = false: a group stage says how many it
// excluded rather than being skipped.
struct GroupSpec {
  bool enabled = false;
  std::vector<std::string> across;
};

// A named protocol of a section (`compression.protocol: fast`): values for
// some of the section's parameters, picked by one name. It resolves to
// ordinary parameter values before any key is computed, so a key holds the
// resolved values and never the name (the preset parameter itself is out of
// the key); values a recipe sets itself, in the file or in a sweep, win.
// A parameter a preset leaves out takes its ParamSpec default, so the
// preset that sets nothing is exactly the defaults.
struct ParamPreset {
  std::string name;
  std::string doc;
  nlohmann::json values = nlohmann::json::object();  // parameter name -> value
};

// What one run of a stage costs, for the resources a scheduler is asked
// for: CPU seconds on one core for N particles (a measured fit), the
// section parameter that holds its MPI ranks, and how many particles one
// rank should have at least when that parameter is `auto`
// (stages/stage_ranks.h).
struct CostModel {
  std::function<double(double particles)> cpu_seconds;  // unset: seconds at most
  std::string ranks_param;  // empty: the stage uses one core
  double particles_per_rank = 0.0;  // 0: `auto` means one rank
};

struct StageSpec {
  std::string name;
  int version = 1;
  std::string section;                  // recipe section of its parameters
  std::vector<ParamSpec> params;        // the parameters of that section
  std::vector<std::string> extra_reads; // other recipe paths it reads, e.g. "components"
  std::vector<StageInput> inputs;       // upstream results
  std::vector<std::string> provides;    // output names a recipe may request
  bool uses_seed = false;               // a seed enters the key
  std::string tool_identity;            // external tools that change the result
  std::string summary;                  // one line for --help and docs
  std::vector<TableSpec> tables;        // result tables beyond the scalars
  GroupSpec group;                      // set for stages over many scenes
  // Named presets of this section's parameters, chosen by the String
  // parameter `preset_param` (whose choices are the presets' names).
  std::string preset_param;
  std::vector<ParamPreset> presets;
  // Rules across this stage's parameters (one a multiple of another, a
  // switch that must be on), checked for every scene before anything runs,
  // on the scene's parameters (presets and sweep resolved). Throws
  // ParamError naming the offending parameter; unset: nothing to check.
  std::function<void(const nlohmann::json& scene_params)> validate;
  // The fewest particles the stage can work with (a LAMMPS run of a
  // handful of spheres only burns its step budget); 0: any number.
  std::uint64_t min_particles = 0;
  CostModel cost;
};

// One member scene of a group stage.
struct GroupMember {
  nlohmann::json point;   // swept path -> value at this scene
  int replicate = 1;
  nlohmann::json params;  // the scene's parameters
  std::map<std::string, std::filesystem::path> inputs;  // slot -> result folder (ok only)
  bool ok = true;         // false: an input failed, was invalid or was skipped
};

struct Scalar {
  std::string name;
  double value = 0.0;
  std::string unit;
};

struct ComponentScalar {
  int component = 0;  // index in the recipe's component list
  std::string name;
  double value = 0.0;
  std::string unit;
};

struct StageResult {
  std::vector<Scalar> scalars;
  std::vector<ComponentScalar> component_scalars;
  // Rows of the stage's declared tables, values in column order.
  std::map<std::string, std::vector<std::vector<nlohmann::json>>> table_rows;
  void add_row(const std::string& table, std::vector<nlohmann::json> row) {
    table_rows[table].push_back(std::move(row));
  }
  void add(std::string name, double value, std::string unit = "") {
    scalars.push_back({std::move(name), value, std::move(unit)});
  }
  void add_component(int component, std::string name, double value, std::string unit = "") {
    component_scalars.push_back({component, std::move(name), value, std::move(unit)});
  }
};

nlohmann::json to_json(const StageResult& result);
StageResult stage_result_from_json(const nlohmann::json& json);

// A stage failed. `physically_invalid` separates a result that exists but
// must not be used (NaN, lost atoms, overlaps over the limit, no
// convergence) from an error (bad input data, a crash).
class StageFailure : public std::runtime_error {
 public:
  StageFailure(const std::string& message, bool physically_invalid = false)
      : std::runtime_error(message), physically_invalid_(physically_invalid) {}
  bool physically_invalid() const { return physically_invalid_; }

 private:
  bool physically_invalid_;
};

// A recipe parameter value that breaks a rule of its stage: `paths` name
// the parameters involved ("compression.initial_steps" first, then
// "compression.check_interval"), so the recipe loader can point at the
// first of them the recipe sets. A StageFailure too, so the same check run
// by the stage itself fails the stage.
class ParamError : public StageFailure {
 public:
  ParamError(std::vector<std::string> paths, const std::string& message)
      : StageFailure(message), paths_(std::move(paths)) {}
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  std::vector<std::string> paths_;
};

struct StageContext {
  nlohmann::json params;  // the recipe restricted to what the stage reads, defaults filled in
  std::map<std::string, std::filesystem::path> inputs;  // input slot -> upstream result folder
  std::vector<GroupMember> members;                      // group stages only
  std::filesystem::path output_dir;                      // write artifacts here
  std::filesystem::path checkpoint_dir;                  // survives an interrupted attempt
  std::uint64_t seed = 0;
  store::ArtifactIdentity identity;                      // for the HDF5 attributes
  std::function<void(const std::string&)> report_progress = [](const std::string&) {};

  const std::filesystem::path& input(const std::string& slot) const;
};

class Stage {
 public:
  virtual ~Stage() = default;
  virtual const StageSpec& spec() const = 0;
  virtual StageResult run(const StageContext& context) const = 0;
};

}  // namespace ppipe::stages
