// `ppipe status RECIPE`: per stage, how many stage instances are done,
// cached, failed, skipped or pending, for the recipe as it is now; with
// --scenes each scene's stages, with --failed each failure, with --json all
// of it for programs. Only reads: the database is opened read-only.
#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

#include "pipeline/campaign_state.h"
#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/cli/table_printer.h"
#include "pipeline/read_only_database.h"

namespace ppipe::cli {

namespace {

using pipeline::CampaignState;
using pipeline::InstanceState;
using nlohmann::ordered_json;

struct StatusArguments {
  std::string recipe;
  std::string store;
  bool scenes = false;
  bool failed = false;
  bool json = false;
  std::vector<std::string> sets;  // --set section.param=value, as `ppipe run` takes them
};

struct Counts {
  std::int64_t done = 0, cached = 0, failed = 0, invalid = 0, skipped = 0, pending = 0;
  void add(InstanceState state) {
    switch (state) {
      case InstanceState::Done: ++done; break;
      case InstanceState::Cached: ++cached; break;
      case InstanceState::Failed: ++failed; break;
      case InstanceState::Invalid: ++invalid; break;
      case InstanceState::Skipped: ++skipped; break;
      case InstanceState::Pending: ++pending; break;
    }
  }
};

bool is_failure(InstanceState state) {
  return state == InstanceState::Failed || state == InstanceState::Invalid ||
         state == InstanceState::Skipped;
}

// Per stage in pipeline order, then the campaign's total.
std::vector<std::pair<std::string, Counts>> stage_counts(const CampaignState& state) {
  std::map<std::string, Counts> by_stage;
  for (const auto& instance : state.instances) by_stage[instance.stage].add(instance.state);
  std::vector<std::pair<std::string, Counts>> ordered;
  Counts total;
  for (const auto* stage : stages::default_registry().all()) {
    const auto it = by_stage.find(stage->spec().name);
    if (it == by_stage.end()) continue;
    ordered.push_back(*it);
  }
  for (const auto& instance : state.instances) total.add(instance.state);
  ordered.emplace_back("campaign", total);
  return ordered;
}

// The scene a stage instance's record is filed under: for a shared or a
// group instance, the first scene that uses it.
std::int64_t scene_id_of_instance(const CampaignState& state, const pipeline::Plan& plan,
                                  std::size_t node) {
  return state.scenes[plan.nodes[node].scenes.front()].scene_id;
}

pipeline::SqlValue cell(const nlohmann::json& value) {
  if (value.is_number_integer()) return value.get<std::int64_t>();
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

void print_stage_table(const CampaignState& state) {
  ResultTable table;
  // The failed column counts physically invalid results too.
  table.columns = {"stage", "done", "cached", "failed", "skipped", "pending"};
  for (const auto& [stage, c] : stage_counts(state)) {
    table.rows.push_back({stage, c.done, c.cached, c.failed + c.invalid, c.skipped, c.pending});
  }
  print_table(stdout, table, TableFormat::Aligned);
}

void print_scene_table(const CampaignState& state, const pipeline::Plan& plan) {
  ResultTable table;
  table.columns = {"scene"};
  // Every scene sweeps the same paths, in recipe order.
  if (!plan.scenes.empty()) {
    for (const auto& [path, value] : plan.scenes.front().point) table.columns.push_back(path);
  }
  table.columns.push_back("rep");
  std::vector<std::string> stage_names;
  for (const auto* stage : stages::default_registry().all()) {
    for (const auto& instance : state.instances) {
      if (instance.stage == stage->spec().name) {
        stage_names.push_back(instance.stage);
        break;
      }
    }
  }
  for (const auto& name : stage_names) table.columns.push_back(name);
  for (const auto& scene : state.scenes) {
    std::vector<pipeline::SqlValue> row;
    row.push_back(scene.scene_id >= 0 ? pipeline::SqlValue(scene.scene_id)
                                      : pipeline::SqlValue(std::string("new")));
    for (const auto& [path, value] : scene.scene->point) row.push_back(cell(value));
    row.push_back(static_cast<std::int64_t>(scene.scene->replicate));
    for (const auto& name : stage_names) {
      std::string shown = "-";  // this scene does not need the stage
      for (std::size_t n : scene.instances) {
        if (state.instances[n].stage == name) shown = instance_state_name(state.instances[n].state);
      }
      row.push_back(shown);
    }
    table.rows.push_back(std::move(row));
  }
  print_table(stdout, table, TableFormat::Aligned);
}

void print_failures(const CampaignState& state, const pipeline::Plan& plan) {
  std::size_t count = 0;
  for (std::size_t n = 0; n < state.instances.size(); ++n) {
    const auto& instance = state.instances[n];
    if (!is_failure(instance.state)) continue;
    ++count;
    const std::int64_t scene_id = scene_id_of_instance(state, plan, n);
    const auto& scene = plan.scenes[plan.nodes[n].scenes.front()];
    std::printf("%s scene %s (%s): %s: %s\n", instance.stage.c_str(),
                scene_id >= 0 ? std::to_string(scene_id).c_str() : "new", scene.label.c_str(),
                instance_state_name(instance.state),
                instance.error.empty() ? "(no error recorded)" : instance.error.c_str());
    if (!instance.log.empty()) std::printf("    log: %s\n", instance.log.c_str());
  }
  if (count == 0) std::printf("no failed, invalid or skipped stage\n");
}

ordered_json counts_json(const Counts& c) {
  return ordered_json{{"done", c.done},       {"cached", c.cached},   {"failed", c.failed},
                      {"invalid", c.invalid}, {"skipped", c.skipped}, {"pending", c.pending}};
}

// The provenance the campaign's last run recorded (docs/database.md,
// campaigns), as column -> text; empty when it recorded none (a campaign
// last run by an older ppipe, or one that never ran).
std::vector<std::pair<std::string, std::string>> recorded_provenance(
    pipeline::SqliteConnection& database, const std::string& campaign) {
  static const char* const kColumns[] = {
      "ppipe_version", "git_commit", "build_type", "lammps_version", "voro_version",
      "hdf5_version", "host", "command_line", "recipe_overrides", "provenance_recorded_at"};
  std::string columns;
  for (const char* column : kColumns) columns += std::string(columns.empty() ? "" : ", ") + column;
  auto query = database.prepare("SELECT " + columns + " FROM campaigns WHERE name = ?1");
  query.bind(1, campaign);
  std::vector<std::pair<std::string, std::string>> fields;
  if (!query.step() || std::holds_alternative<std::nullptr_t>(query.column(0))) return fields;
  for (int i = 0; i < static_cast<int>(std::size(kColumns)); ++i) {
    fields.emplace_back(kColumns[i], query.column_text(i));
  }
  return fields;
}

void print_provenance(const std::vector<std::pair<std::string, std::string>>& fields,
                      const std::string& campaign) {
  if (fields.empty()) {
    std::printf("\nno provenance recorded (the campaign never ran, or its last run was by a ppipe that did not record it)\n");
    return;
  }
  std::map<std::string, std::string> f(fields.begin(), fields.end());
  std::printf("\nlast run %s on %s: %s\n", f["provenance_recorded_at"].c_str(), f["host"].c_str(),
              f["command_line"].c_str());
  std::printf("  ppipe %s, commit %s, %s build; LAMMPS %s, Voro++ %s, HDF5 %s\n",
              f["ppipe_version"].c_str(), f["git_commit"].c_str(), f["build_type"].c_str(),
              f["lammps_version"].c_str(), f["voro_version"].c_str(), f["hdf5_version"].c_str());
  const auto overrides = nlohmann::json::parse(f["recipe_overrides"], nullptr, false);
  std::string set;
  if (overrides.is_array()) {
    for (const auto& item : overrides) set += " --set " + item.get<std::string>();
  }
  std::printf("  recipe: %s (`ppipe recipe --campaign %s` prints it)\n",
              set.empty() ? "the file as it was" : ("the file with" + set).c_str(),
              campaign.c_str());
}

void print_json(const pipeline::Recipe& recipe, const CampaignState& state,
                const pipeline::Plan& plan,
                const std::vector<std::pair<std::string, std::string>>& provenance) {
  ordered_json out;
  out["campaign"] = recipe.campaign;
  out["scenes"] = state.scenes.size();
  out["stage_instances"] = state.instances.size();
  ordered_json stages_json = ordered_json::array();
  for (const auto& [stage, c] : stage_counts(state)) {
    if (stage == "campaign") {
      out["counts"] = counts_json(c);
      continue;
    }
    ordered_json entry{{"stage", stage}};
    entry.update(counts_json(c));
    stages_json.push_back(entry);
  }
  out["stages"] = stages_json;
  ordered_json scenes_json = ordered_json::array();
  for (const auto& scene : state.scenes) {
    ordered_json point = ordered_json::object();
    for (const auto& [path, value] : scene.scene->point) point[path] = value;
    ordered_json stage_states = ordered_json::object();
    for (std::size_t n : scene.instances) {
      stage_states[state.instances[n].stage] = instance_state_name(state.instances[n].state);
    }
    scenes_json.push_back(ordered_json{
        {"scene_id", scene.scene_id >= 0 ? ordered_json(scene.scene_id) : ordered_json(nullptr)},
        {"label", scene.scene->label},
        {"point", point},
        {"replicate", scene.scene->replicate},
        {"stages", stage_states}});
  }
  out["scene_states"] = scenes_json;
  ordered_json failures = ordered_json::array();
  for (std::size_t n = 0; n < state.instances.size(); ++n) {
    const auto& instance = state.instances[n];
    if (!is_failure(instance.state)) continue;
    const std::int64_t scene_id = scene_id_of_instance(state, plan, n);
    failures.push_back(ordered_json{
        {"scene_id", scene_id >= 0 ? ordered_json(scene_id) : ordered_json(nullptr)},
        {"stage", instance.stage},
        {"status", instance_state_name(instance.state)},
        {"error", instance.error},
        {"log", instance.log.empty() ? ordered_json(nullptr) : ordered_json(instance.log.string())},
        {"key", instance.key}});
  }
  out["failures"] = failures;
  if (provenance.empty()) {
    out["provenance"] = nullptr;
  } else {
    ordered_json fields = ordered_json::object();
    for (const auto& [name, value] : provenance) {
      fields[name] = name == "recipe_overrides" ? ordered_json::parse(value, nullptr, false)
                                                : ordered_json(value);
    }
    out["provenance"] = fields;
  }
  std::printf("%s\n", out.dump(1).c_str());
}

int status(const StatusArguments& args) {
  const auto recipe = pipeline::load_recipe(args.recipe, stages::default_registry(), args.sets);
  const auto store_dir = locate_store(args.store, args.recipe, StoreNeed::Existing);
  const auto database = pipeline::open_results_for_reading(store_dir);
  const auto plan = pipeline::make_plan(recipe, stages::default_registry());
  const CampaignState state = pipeline::campaign_state(plan, stages::default_registry(),
                                                       recipe.campaign, *database, store_dir);

  const auto provenance = recorded_provenance(*database, recipe.campaign);
  if (args.json) {
    print_json(recipe, state, plan, provenance);
  } else {
    std::printf("campaign %s: %zu scenes, %zu stage instances\n", recipe.campaign.c_str(),
                plan.scenes.size(), state.instances.size());
    if (args.scenes) print_scene_table(state, plan);
    if (args.failed) print_failures(state, plan);
    if (!args.scenes && !args.failed) {
      print_stage_table(state);
      print_provenance(provenance, recipe.campaign);
    }
  }
  // A script that watches a campaign learns of a failure from the exit code,
  // as from `ppipe run`'s (physically invalid counts as failed).
  for (const auto& instance : state.instances) {
    if (instance.state == InstanceState::Failed || instance.state == InstanceState::Invalid) {
      return kExitStageFailed;
    }
  }
  return kExitOk;
}

}  // namespace

void add_status_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<StatusArguments>();
  CLI::App* command = app.add_subcommand("status", "Done, cached, failed and pending stages of a campaign");
  command->add_option("recipe", args->recipe, "the recipe (YAML)")->required();
  command->add_option("--store", args->store,
                      "the store folder (default: $PPIPE_STORE, else .ppipe/ beside the recipe)");
  command->add_option("--set", args->sets,
                      "the recipe with this override, section.param=value, as `ppipe run --set` "
                      "takes it (repeatable)")
      ->expected(1)
      ->take_all();
  auto* scenes = command->add_flag("--scenes", args->scenes,
                                   "one row per scene: its swept values and each stage's state");
  auto* failed = command->add_flag("--failed", args->failed,
                                   "each failed, invalid or skipped stage with its error and log");
  command->add_flag("--json", args->json, "all of it as one JSON object")
      ->excludes(scenes)
      ->excludes(failed);
  command->callback([args, &exit_code] {
    make_absolute(args->recipe);
    make_absolute(args->store);
    exit_code = guarded("status", [&] { return status(*args); });
  });
}

}  // namespace ppipe::cli
