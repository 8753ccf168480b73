// `ppipe status RECIPE`: per stage, how many (scene, stage) pairs are done,
// cached, failed, skipped or pending, for the recipe as it is now.
#include <fmt/format.h>

#include <map>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/cli/table_printer.h"
#include "pipeline/plan.h"
#include "pipeline/workspace.h"

namespace ppipe::cli {

namespace {

struct StatusArguments {
  std::string recipe;
  std::string store;
};

struct Counts {
  std::int64_t done = 0, cached = 0, failed = 0, skipped = 0, pending = 0;
};

int status(const StatusArguments& args) {
  const auto recipe = pipeline::load_recipe(args.recipe, stages::default_registry());
  auto workspace =
      pipeline::open_workspace(locate_store(args.store, args.recipe, StoreNeed::Existing));
  const auto plan = pipeline::make_plan(recipe, stages::default_registry());
  auto& db = workspace.database->connection();

  // Last recorded state of each (scene, stage), by sweep point and replicate.
  auto runs = db.prepare(
      "SELECT s.point_digest, s.replicate, r.stage, r.key, r.status FROM stage_runs r "
      "JOIN scenes s ON s.scene_id = r.scene_id JOIN campaigns c ON c.campaign_id = s.campaign_id "
      "WHERE c.name = ?1");
  runs.bind(1, recipe.campaign);
  std::map<std::tuple<std::string, std::int64_t, std::string>, std::pair<std::string, std::string>>
      recorded;
  while (runs.step()) {
    recorded[{runs.column_text(0), runs.column_int(1), runs.column_text(2)}] = {
        runs.column_text(3), runs.column_text(4)};
  }

  std::vector<std::string> stage_order;
  std::map<std::string, Counts> counts;
  for (const auto& scene : plan.scenes) {
    for (const auto& [stage, node_index] : plan.scene_nodes[scene.index]) {
      const auto& node = plan.nodes[node_index];
      if (!counts.count(stage)) stage_order.push_back(stage);
      Counts& c = counts[stage];
      const auto found = recorded.find({scene.point_digest, scene.replicate, stage});
      const bool same_key = found != recorded.end() && found->second.first == node.key;
      const std::string state = same_key ? found->second.second : "";
      if (std::filesystem::exists(workspace.store->object_dir(node.key))) {
        (state == "done" ? c.done : c.cached)++;
      } else if (state == "failed" || state == "invalid") {
        c.failed++;
      } else if (state == "skipped") {
        c.skipped++;
      } else {
        c.pending++;
      }
    }
  }
  // Pipeline order, as the registry lists the stages.
  std::vector<std::string> ordered;
  for (const auto* stage : stages::default_registry().all()) {
    if (counts.count(stage->spec().name)) ordered.push_back(stage->spec().name);
  }
  std::printf("campaign %s: %zu scenes, %zu stage instances\n", recipe.campaign.c_str(),
              plan.scenes.size(), plan.nodes.size());
  ResultTable table;
  table.columns = {"stage", "done", "cached", "failed", "skipped", "pending"};
  Counts total;
  for (const auto& stage : ordered) {
    const Counts& c = counts[stage];
    table.rows.push_back({stage, c.done, c.cached, c.failed, c.skipped, c.pending});
    total.done += c.done;
    total.cached += c.cached;
    total.failed += c.failed;
    total.skipped += c.skipped;
    total.pending += c.pending;
  }
  table.rows.push_back({std::string("campaign"), total.done, total.cached, total.failed,
                        total.skipped, total.pending});
  print_table(stdout, table, TableFormat::Aligned);
  // A script that watches a campaign learns of a failure from the exit code,
  // as from `ppipe run`'s (the failed column counts physically invalid too).
  return total.failed > 0 ? kExitStageFailed : kExitOk;
}

}  // namespace

void add_status_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<StatusArguments>();
  CLI::App* command = app.add_subcommand("status", "Done, cached, failed and pending stages of a campaign");
  command->add_option("recipe", args->recipe, "the recipe (YAML)")->required();
  command->add_option("--store", args->store, "the store folder (default: $PPIPE_STORE, else .ppipe/ beside the recipe)");
  command->callback([args, &exit_code] {
    make_absolute(args->recipe);
    make_absolute(args->store);
    exit_code = guarded("status", [&] { return status(*args); });
  });
}

}  // namespace ppipe::cli
