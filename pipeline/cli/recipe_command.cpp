// `ppipe recipe --campaign NAME`: the effective recipe the campaign's last
// run used (its file with the --set overrides applied), from the database
// alone: enough to run the campaign again. Only reads.
#include <fmt/format.h>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/closest_name.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/read_only_database.h"

namespace ppipe::cli {

namespace {

struct RecipeArguments {
  std::string campaign;
  std::string store;
  bool file = false;
};

int print_recipe(const RecipeArguments& args) {
  const auto store_dir = locate_store(args.store, "", StoreNeed::Existing);
  const auto database = pipeline::open_results_for_reading(store_dir);
  auto query = database->prepare(fmt::format(
      "SELECT {} FROM campaigns WHERE name = ?1",
      args.file ? "recipe_text" : "effective_recipe"));
  query.bind(1, args.campaign);
  if (!query.step()) {
    std::vector<std::string> names;
    auto all = database->prepare("SELECT name FROM campaigns ORDER BY name");
    while (all.step()) names.push_back(all.column_text(0));
    std::string message = fmt::format("no campaign '{}' in {}", args.campaign, store_dir.string());
    if (const auto near = closest_name(args.campaign, names)) {
      message += "; did you mean '" + *near + "'?";
    }
    std::string listed;
    for (const auto& name : names) listed += (listed.empty() ? "" : ", ") + name;
    message += " (campaigns: " + (listed.empty() ? std::string("none") : listed) + ")";
    throw std::invalid_argument(message);
  }
  if (std::holds_alternative<std::nullptr_t>(query.column(0))) {
    throw std::invalid_argument(fmt::format(
        "campaign '{}' was last run by a ppipe that did not record its recipe; run it again "
        "to record it", args.campaign));
  }
  const std::string text = query.column_text(0);
  std::fwrite(text.data(), 1, text.size(), stdout);
  return kExitOk;
}

}  // namespace

void add_recipe_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RecipeArguments>();
  CLI::App* command = app.add_subcommand(
      "recipe", "Print the recipe a campaign's last run used (with its --set overrides applied)");
  command->add_option("--campaign", args->campaign, "the campaign's name")->required();
  command->add_option("--store", args->store,
                      "the store folder (default: $PPIPE_STORE, else the nearest .ppipe/ here "
                      "or above)");
  command->add_flag("--file", args->file,
                    "the recipe file's text as that run read it, without the overrides");
  command->callback([args, &exit_code] {
    make_absolute(args->store);
    exit_code = guarded("recipe", [&] { return print_recipe(*args); });
  });
}

}  // namespace ppipe::cli
