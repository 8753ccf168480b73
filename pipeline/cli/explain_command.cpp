// `ppipe explain RECIPE`: why each stage will run (or why not).
#include <fmt/format.h>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/stage_name.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/plan.h"
#include "pipeline/stage_key.h"
#include "pipeline/workspace.h"
#include "store/atomic_dir.h"

namespace ppipe::cli {

namespace {

struct ExplainArguments {
  std::string recipe;
  std::string store;
  std::int64_t scene = -1;
  std::string stage;
};

int explain(const ExplainArguments& args) {
  const auto recipe = pipeline::load_recipe(args.recipe, stages::default_registry());
  const std::string stage_filter =
      args.stage.empty() ? "" : resolve_stage_name(args.stage, stages::default_registry()).spec().name;
  auto workspace =
      pipeline::open_workspace(locate_store(args.store, args.recipe, StoreNeed::Existing));
  const auto plan = pipeline::make_plan(recipe, stages::default_registry());
  auto& db = workspace.database->connection();

  auto scene_id_of = db.prepare(
      "SELECT s.scene_id FROM scenes s JOIN campaigns c ON c.campaign_id = s.campaign_id "
      "WHERE c.name = ?1 AND s.point_digest = ?2 AND s.replicate = ?3");
  auto previous = db.prepare(
      "SELECT r.key, o.key_text FROM stage_runs r LEFT JOIN objects o ON o.key = r.key "
      "WHERE r.scene_id = ?1 AND r.stage = ?2");
  bool any = false;
  for (const auto& scene : plan.scenes) {
    scene_id_of.reset();
    scene_id_of.bind(1, recipe.campaign).bind(2, scene.point_digest)
        .bind(3, static_cast<std::int64_t>(scene.replicate));
    const std::int64_t scene_id = scene_id_of.step() ? scene_id_of.column_int(0) : -1;
    if (args.scene >= 0 && scene_id != args.scene) continue;
    for (const auto* stage : stages::default_registry().all()) {
      const std::string& name = stage->spec().name;
      const auto it = plan.scene_nodes[scene.index].find(name);
      if (it == plan.scene_nodes[scene.index].end()) continue;
      if (!stage_filter.empty() && name != stage_filter) continue;
      any = true;
      const auto& node = plan.nodes[it->second];
      const std::string who = scene_id >= 0 ? fmt::format("scene {}", scene_id)
                                            : fmt::format("new scene ({})", scene.label);
      if (std::filesystem::exists(workspace.store->object_dir(node.key))) {
        std::printf("%s %s: up to date (key %s)\n", name.c_str(), who.c_str(), node.key.c_str());
        continue;
      }
      std::string old_text;
      std::string old_key;
      if (scene_id >= 0) {
        previous.reset();
        previous.bind(1, scene_id).bind(2, name);
        if (previous.step()) {
          old_key = previous.column_text(0);
          old_text = previous.column_text(1);
        }
      }
      if (old_key.empty()) {
        std::printf("%s %s: will run: no stored result\n", name.c_str(), who.c_str());
      } else if (old_key == node.key) {
        std::printf("%s %s: will run: the last attempt did not finish or failed\n", name.c_str(),
                    who.c_str());
      } else if (old_text.empty()) {
        std::printf("%s %s: will run: the key changed (the previous result is not indexed)\n",
                    name.c_str(), who.c_str());
      } else {
        std::printf("%s %s: will run:\n", name.c_str(), who.c_str());
        for (const auto& line : pipeline::key_differences(old_text, node.key_text)) {
          std::printf("    %s\n", line.c_str());
        }
      }
    }
  }
  if (!any) throw std::invalid_argument("nothing matches the --scene/--stage given");
  return kExitOk;
}

}  // namespace

void add_explain_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExplainArguments>();
  CLI::App* command = app.add_subcommand("explain", "Why each stage will run: which key field changed");
  command->add_option("recipe", args->recipe, "the recipe (YAML)")->required();
  command->add_option("--store", args->store, "the store folder (default: $PPIPE_STORE, else .ppipe/ beside the recipe)");
  command->add_option("--scene", args->scene, "only this scene id");
  command->add_option("--stage", args->stage,
                      "only this stage (its name, recipe section or output name)");
  command->callback([args, &exit_code] {
    make_absolute(args->recipe);
    make_absolute(args->store);
    exit_code = guarded("explain", [&] { return explain(*args); });
  });
}

}  // namespace ppipe::cli
