// `ppipe explain RECIPE`: why each stage will run (or why not). First one
// line counting what will run by reason, then only what will run; --all
// lists the stages that are up to date too. Only reads.
#include <fmt/format.h>

#include <map>
#include <set>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/stage_name.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/plan.h"
#include "pipeline/read_only_database.h"
#include "pipeline/run_targets.h"
#include "pipeline/stage_key.h"
#include "store/content_store.h"

namespace fs = std::filesystem;

namespace ppipe::cli {

namespace {

struct ExplainArguments {
  std::string recipe;
  std::string store;
  std::int64_t scene = -1;
  std::string stage;
  bool all = false;
  std::string until;  // as `ppipe run --until`
  std::string force;  // as `ppipe run --force`
  std::vector<std::string> sets;  // --set section.param=value, as `ppipe run` takes them
};

// Why a stage instance will run, or why not; the order is the summary's.
enum class Reason { NewKey, ParameterChanged, InputChanged, NotIndexed, FailedBefore, Unfinished,
                    Forced, UpToDate, NotNeeded };

const char* reason_in_summary(Reason reason) {
  switch (reason) {
    case Reason::NewKey: return "new key";
    case Reason::ParameterChanged: return "parameter changed";
    case Reason::InputChanged: return "input changed";
    case Reason::NotIndexed: return "key changed";
    case Reason::FailedBefore: return "failed before";
    case Reason::Unfinished: return "unfinished";
    case Reason::Forced: return "forced";
    case Reason::UpToDate: return "cached";
    case Reason::NotNeeded: return "not needed";
  }
  return "";
}

bool will_run(Reason reason) { return reason != Reason::UpToDate && reason != Reason::NotNeeded; }

struct Explanation {
  std::size_t node = 0;
  std::string who;  // "place scene 1", "place new scene (phi0=0.1, rep 1)"
  Reason reason = Reason::NewKey;
  std::vector<std::string> details;  // the key fields that changed
  std::string last_status;           // of the last recorded attempt
  std::string last_error;
};

// The last recorded attempt of one (scene, stage): its key, that key's
// text if the object is indexed, its status and error.
struct LastAttempt {
  std::string key, key_text, status, error;
};

Reason reason_for(const pipeline::PlanNode& node, const LastAttempt& last,
                  std::vector<std::string>& details) {
  if (last.key.empty()) return Reason::NewKey;
  if (last.key == node.key) {
    const bool failed = last.status == "failed" || last.status == "invalid" ||
                        last.status == "skipped";
    return failed ? Reason::FailedBefore : Reason::Unfinished;
  }
  if (last.key_text.empty()) return Reason::NotIndexed;
  details = pipeline::key_differences(last.key_text, node.key_text);
  for (const auto& line : details) {
    if (line.rfind("input ", 0) != 0) return Reason::ParameterChanged;
  }
  return Reason::InputChanged;
}

std::string summary_line(const std::vector<Explanation>& explained) {
  std::map<Reason, std::size_t> counts;
  std::size_t to_run = 0;
  for (const auto& e : explained) {
    ++counts[e.reason];
    if (will_run(e.reason)) ++to_run;
  }
  std::string line = fmt::format("{} to run", to_run);
  std::string reasons;
  for (const auto& [reason, n] : counts) {
    if (will_run(reason)) reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", n,
                                                 reason_in_summary(reason));
  }
  if (!reasons.empty()) line += ": " + reasons;
  line += fmt::format("; {} cached", counts[Reason::UpToDate]);
  if (counts[Reason::NotNeeded]) line += fmt::format("; {} not needed", counts[Reason::NotNeeded]);
  return line;
}

void print_explanation(const Explanation& e, const pipeline::PlanNode& node) {
  switch (e.reason) {
    case Reason::UpToDate:
      std::printf("%s: up to date (key %s)\n", e.who.c_str(), node.key.c_str());
      break;
    case Reason::NotNeeded:
      std::printf("%s: not needed (what uses it is stored)\n", e.who.c_str());
      break;
    case Reason::NewKey:
      std::printf("%s: will run: no stored result\n", e.who.c_str());
      break;
    case Reason::FailedBefore:
      std::printf("%s: will run: the last attempt %s\n", e.who.c_str(),
                  e.last_status == "invalid"   ? "was physically invalid"
                  : e.last_status == "skipped" ? "was skipped"
                                               : "failed");
      break;
    case Reason::Unfinished:
      std::printf("%s: will run: the last attempt did not finish\n", e.who.c_str());
      break;
    case Reason::Forced:
      std::printf("%s: will run: forced (stored, computed again)\n", e.who.c_str());
      break;
    case Reason::NotIndexed:
      std::printf("%s: will run: the key changed (the previous result is not indexed)\n",
                  e.who.c_str());
      break;
    case Reason::ParameterChanged:
    case Reason::InputChanged:
      std::printf("%s: will run:\n", e.who.c_str());
      for (const auto& line : e.details) std::printf("    %s\n", line.c_str());
      break;
  }
  const bool failed = e.last_status == "failed" || e.last_status == "invalid" ||
                      e.last_status == "skipped";
  if (will_run(e.reason) && failed && !e.last_error.empty()) {
    std::printf("    stored error: %s\n", e.last_error.c_str());
  }
}

int explain(const ExplainArguments& args) {
  const auto& registry = stages::default_registry();
  const auto recipe = pipeline::load_recipe(args.recipe, registry, args.sets);
  const std::string stage_filter =
      args.stage.empty() ? "" : resolve_stage_name(args.stage, registry).spec().name;
  const fs::path store_dir = locate_store(args.store, args.recipe, StoreNeed::Existing);
  const auto database = pipeline::open_results_for_reading(store_dir);
  const auto plan = pipeline::make_plan(recipe, registry);
  std::vector<bool> present(plan.nodes.size());
  for (std::size_t n = 0; n < plan.nodes.size(); ++n) {
    present[n] = fs::exists(store::ContentStore::object_dir(store_dir, plan.nodes[n].key));
  }
  pipeline::RunTargets targets;
  if (!args.until.empty()) targets.until = resolve_stage_name(args.until, registry, "--until").spec().name;
  if (!args.force.empty()) targets.force = resolve_stage_name(args.force, registry, "--force").spec().name;
  const pipeline::TargetSelection selection =
      pipeline::select_targets(plan, recipe, registry, present, targets);
  const std::vector<bool>& needed = selection.needed;

  auto scene_id_of = database->prepare(
      "SELECT s.scene_id FROM scenes s JOIN campaigns c ON c.campaign_id = s.campaign_id "
      "WHERE c.name = ?1 AND s.point_digest = ?2 AND s.replicate = ?3");
  auto previous = database->prepare(
      "SELECT r.key, COALESCE(o.key_text, ''), r.status, COALESCE(r.error, '') FROM stage_runs r "
      "LEFT JOIN objects o ON o.key = r.key WHERE r.scene_id = ?1 AND r.stage = ?2");
  std::vector<Explanation> explained;
  std::set<std::size_t> seen;  // a shared instance is explained once, under its first scene
  for (const auto& scene : plan.scenes) {
    scene_id_of.reset();
    scene_id_of.bind(1, recipe.campaign).bind(2, scene.point_digest)
        .bind(3, static_cast<std::int64_t>(scene.replicate));
    const std::int64_t scene_id = scene_id_of.step() ? scene_id_of.column_int(0) : -1;
    if (args.scene >= 0 && scene_id != args.scene) continue;
    for (const auto* stage : registry.all()) {
      const std::string& name = stage->spec().name;
      const auto it = plan.scene_nodes[scene.index].find(name);
      if (it == plan.scene_nodes[scene.index].end()) continue;
      if (!stage_filter.empty() && name != stage_filter) continue;
      if (!seen.insert(it->second).second) continue;
      const auto& node = plan.nodes[it->second];
      Explanation e;
      e.node = it->second;
      e.who = name + (scene_id >= 0 ? fmt::format(" scene {}", scene_id)
                                    : fmt::format(" new scene ({})", scene.label));
      const std::size_t sharing = node.group ? node.members.size() : node.scenes.size();
      if (sharing > 1) e.who += fmt::format(" (+{} scenes)", sharing - 1);
      LastAttempt last;
      if (scene_id >= 0) {
        previous.reset();
        previous.bind(1, scene_id).bind(2, name);
        if (previous.step()) {
          last = {previous.column_text(0), previous.column_text(1), previous.column_text(2),
                  previous.column_text(3)};
        }
      }
      e.last_status = last.status;
      e.last_error = last.error;
      if (selection.forced[it->second] && present[it->second]) {
        e.reason = Reason::Forced;
      } else if (present[it->second]) {
        e.reason = Reason::UpToDate;
      } else if (!needed[it->second]) {
        e.reason = Reason::NotNeeded;
      } else {
        e.reason = reason_for(node, last, e.details);
      }
      explained.push_back(std::move(e));
    }
  }
  if (explained.empty()) throw std::invalid_argument("nothing matches the --scene/--stage given");
  std::printf("%s\n", summary_line(explained).c_str());
  for (const auto& e : explained) {
    if (args.all || will_run(e.reason)) print_explanation(e, plan.nodes[e.node]);
  }
  return kExitOk;
}

}  // namespace

void add_explain_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExplainArguments>();
  CLI::App* command = app.add_subcommand(
      "explain", "Why each stage will run: which key field changed, or the error it failed with");
  command->add_option("recipe", args->recipe, "the recipe (YAML)")->required();
  command->add_option("--store", args->store,
                      "the store folder (default: $PPIPE_STORE, else .ppipe/ beside the recipe)");
  command->add_option("--set", args->sets,
                      "the recipe with this override, section.param=value, as `ppipe run --set` "
                      "takes it (repeatable)")
      ->expected(1)
      ->take_all();
  command->add_option("--scene", args->scene, "only this scene id");
  command->add_option("--stage", args->stage,
                      "only this stage (its name, recipe section or output name)");
  command->add_flag("--all", args->all, "list the stages that are up to date too");
  command->add_option("--until", args->until,
                      "as `ppipe run --until`: only what this stage needs counts as needed");
  command->add_option("--force", args->force,
                      "as `ppipe run --force`: this stage and what follows it will run again");
  command->callback([args, &exit_code] {
    make_absolute(args->recipe);
    make_absolute(args->store);
    exit_code = guarded("explain", [&] { return explain(*args); });
  });
}

}  // namespace ppipe::cli
