// `ppipe export SCENE-OR-KEY --stage NAME --format lammps-data|csv`.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/export_output.h"
#include "pipeline/cli/stage_name.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/workspace.h"
#include "stages/particle_export.h"
#include "store/atomic_dir.h"

namespace fs = std::filesystem;

namespace ppipe::cli {

namespace {

struct ExportArguments {
  std::string what;
  std::string stage;
  std::string format = "lammps-data";
  std::string output;
  std::string store;
};

std::string key_for(const ExportArguments& args, pipeline::Workspace& workspace) {
  if (store::is_key(args.what)) return args.what;
  std::int64_t scene = 0;
  try {
    size_t used = 0;
    scene = std::stoll(args.what, &used);
    if (used != args.what.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + args.what + "' is neither a scene id nor a key");
  }
  auto query = workspace.database->connection().prepare(
      "SELECT key FROM scene_stages WHERE scene_id = ?1 AND stage = ?2");
  query.bind(1, scene).bind(2, args.stage);
  if (!query.step()) {
    throw std::invalid_argument(fmt::format("scene {} has no stage '{}'", scene, args.stage));
  }
  return query.column_text(0);
}

int export_particles(const ExportArguments& given) {
  ExportArguments args = given;
  args.stage = resolve_stage_name(given.stage, stages::default_registry()).spec().name;
  auto workspace = pipeline::open_workspace(locate_store(args.store, "", StoreNeed::Existing));
  const std::string key = key_for(args, workspace);
  if (workspace.store->lookup(key) != store::LookupResult::Valid) {
    throw std::invalid_argument("no valid stored result " + key + " (run the campaign first)");
  }
  const fs::path object = workspace.store->object_dir(key);
  const auto manifest = nlohmann::json::parse(store::read_file(object / "manifest.json"));
  if (manifest.at("stage").get<std::string>() != args.stage) {
    throw std::invalid_argument(fmt::format("{} is a result of stage '{}', not '{}'", key,
                                            manifest.at("stage").get<std::string>(), args.stage));
  }
  if (!fs::exists(object / stages::kParticleFileName)) {
    throw std::invalid_argument("stage '" + args.stage + "' has no particles to export");
  }
  const auto state = stages::read_particle_state(object / stages::kParticleFileName);
  std::ostringstream text;
  if (args.format == "csv") {
    stages::write_particle_csv(text, state);
  } else {
    stages::write_lammps_data(text, state,
                              fmt::format("ppipe {} result {} (units: smallest diameter = {} um)",
                                          args.stage, key, state.length_unit_um));
  }
  write_export_output(args.output, workspace.store->root(), text.str());
  return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExportArguments>();
  CLI::App* command = app.add_subcommand(
      "export", "Write a stage's particles as a LAMMPS data file (OVITO opens it) or CSV");
  command->add_option("scene_or_key", args->what, "a scene id, or a result key")->required();
  command->add_option("--stage", args->stage,
                      "the stage whose particles to write (its name, recipe section or output "
                      "name)")
      ->required();
  command->add_option("--format", args->format, "lammps-data or csv")
      ->check(CLI::IsMember({"lammps-data", "csv"}))->capture_default_str();
  command->add_option("-o,--output", args->output, "the file to write (default: standard output)");
  command->add_option("--store", args->store,
                      "the store folder (default: $PPIPE_STORE, else the nearest .ppipe at or "
                      "above the current folder)");
  command->callback([args, &exit_code] {
    make_absolute(args->output);
    make_absolute(args->store);
    exit_code = guarded("export", [&] { return export_particles(*args); });
  });
}

}  // namespace ppipe::cli
