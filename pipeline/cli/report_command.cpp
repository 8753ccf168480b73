// `ppipe report RECIPE_OR_STORE [--campaign NAME] [--scene ID ...] -o DIR`:
// the thesis's figures of a campaign as PNG and SVG with one HTML page
// (docs/report.md). Reads the database and the stored artifacts; runs no
// stage and writes nothing into the store.
// `ppipe report --protocols CSV -o DIR`: the protocol benchmark's run time
// against error, from the CSV of tests/bench/protocol_table.
#include <fmt/format.h>

#include <filesystem>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/recipe.h"
#include "pipeline/report/plot_program.h"
#include "pipeline/report/protocol_figures.h"
#include "pipeline/report/report_figures.h"
#include "pipeline/report/report_source.h"
#include "pipeline/report/report_writer.h"
#include "pipeline/results_database.h"
#include "pipeline/workspace.h"

namespace fs = std::filesystem;

namespace ppipe::cli {

namespace {

struct ReportArguments {
  std::string recipe_or_store;
  std::string campaign;
  std::string store;
  std::vector<std::int64_t> scenes;
  std::string output;
  std::string protocols;
};

bool inside(const fs::path& path, const fs::path& folder) {
  const fs::path a = fs::weakly_canonical(path), b = fs::weakly_canonical(folder);
  auto ai = a.begin();
  for (auto bi = b.begin(); bi != b.end(); ++bi, ++ai) {
    if (ai == a.end() || *ai != *bi) return false;
  }
  return true;
}

void check_output_folder(const std::string& output) {
  if (fs::exists(output) && !fs::is_directory(output)) {
    throw std::invalid_argument(output + " exists and is not a folder");
  }
}

int protocol_report(const ReportArguments& args) {
  check_output_folder(args.output);
  const auto table = report::read_protocol_table(args.protocols);
  const auto figures = report::protocol_figures(table, fs::path(args.protocols).filename().string());
  report::GnuplotProgram gnuplot;
  const auto summary = report::write_report(
      figures, 0, "ppipe report: protocol benchmark",
      fmt::format("Run time against error of the LAMMPS protocols, from {} (tools/bench/"
                  "protocol_bench.sh; docs/performance.md). Drawn by ppipe report on {}.",
                  args.protocols, pipeline::utc_now_iso8601()),
      args.output, gnuplot);
  std::printf("ppipe report: %zu figures drawn, %zu not computed: %s\n", summary.drawn,
              summary.not_computed, (fs::path(args.output) / "index.html").c_str());
  return kExitOk;
}

int report(const ReportArguments& args) {
  if (!args.protocols.empty()) {
    if (!args.recipe_or_store.empty()) {
      throw std::invalid_argument("give a recipe or store, or --protocols, not both");
    }
    return protocol_report(args);
  }
  if (args.recipe_or_store.empty()) {
    throw std::invalid_argument("give a recipe or a store (or --protocols FILE)");
  }
  const fs::path given = args.recipe_or_store;
  fs::path store_dir;
  std::string campaign = args.campaign;
  if (fs::is_directory(given)) {
    store_dir = given;
  } else if (fs::exists(given)) {
    // A recipe: its campaign, in the store it runs in.
    const auto recipe = pipeline::load_recipe(given, stages::default_registry());
    store_dir = locate_store(args.store, given.string(), StoreNeed::Existing);
    if (campaign.empty()) campaign = recipe.campaign;
  } else {
    throw std::invalid_argument("no recipe or store at " + given.string());
  }
  if (inside(args.output, store_dir)) {
    throw std::invalid_argument("the report folder " + args.output +
                                " is inside the store; choose a folder outside it");
  }
  check_output_folder(args.output);
  report::ReportSource source(store_dir, campaign);
  const auto figures = report::report_figures(source, args.scenes);
  std::string components, swept;
  for (const auto& name : source.components()) components += (components.empty() ? "" : ", ") + name;
  for (const auto& path : source.swept_paths()) swept += (swept.empty() ? "" : ", ") + path;
  const std::string campaign_summary = fmt::format(
      "{} active scenes; components in recipe order (the colours of every figure): {}; swept: {}. "
      "Drawn by ppipe report on {} from the store {}, which it did not change.",
      source.scenes().size(), components, swept.empty() ? "nothing" : swept,
      pipeline::utc_now_iso8601(), store_dir.string());
  report::GnuplotProgram gnuplot;
  const auto summary = report::write_report(
      figures, source.components().size(), "ppipe report: campaign " + source.campaign(),
      campaign_summary, args.output, gnuplot);
  std::printf("ppipe report: %zu figures drawn, %zu not computed: %s\n", summary.drawn,
              summary.not_computed, (fs::path(args.output) / "index.html").c_str());
  return kExitOk;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArguments>();
  CLI::App* command = app.add_subcommand(
      "report", "The thesis's figures of a campaign as PNG, SVG and one HTML page (runs nothing)");
  command->add_option("recipe_or_store", args->recipe_or_store, "a recipe (YAML) or a store folder");
  command->add_option("--campaign", args->campaign,
                      "the campaign (default: the recipe's, or the store's only one)");
  command->add_option("--store", args->store,
                      "with a recipe: its store (default: $PPIPE_STORE, else .ppipe/ beside it)");
  command->add_option("--scene", args->scenes,
                      "scene ids whose own figures to draw (default: the campaign's first)");
  command->add_option("--protocols", args->protocols,
                      "instead of a campaign: the protocol benchmark's CSV (protocol_table), "
                      "drawn as run time against error per scene");
  command->add_option("-o,--output", args->output, "the folder to write (created if missing)")
      ->required();
  command->callback([args, &exit_code] {
    make_absolute(args->recipe_or_store);
    make_absolute(args->store);
    make_absolute(args->output);
    make_absolute(args->protocols);
    exit_code = guarded("report", [&] { return report(*args); });
  });
}

}  // namespace ppipe::cli
