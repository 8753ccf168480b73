// `ppipe run RECIPE`: plan, run what the store lacks, record everything.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <chrono>
#include <memory>
#include <thread>

#include "pipeline/campaign_owner.h"
#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/scene_selection.h"
#include "pipeline/cli/stage_name.h"
#include "pipeline/cli/store_location.h"
#include "pipeline/dry_run.h"
#include "pipeline/interrupt.h"
#include "pipeline/local_executor.h"
#include "pipeline/orchestrator.h"
#include "pipeline/slurm/slurm_command_client.h"
#include "pipeline/slurm/slurm_executor.h"
#include "pipeline/slurm/stage_resources.h"
#include "pipeline/slurm/worker_binary.h"
#include "pipeline/workspace.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps/mpi_launch.h"
#include "stages/registry.h"
#include "store/file_lock.h"

namespace ppipe::cli {

namespace {

struct RunArguments {
  std::string recipe;
  std::string store;
  unsigned jobs = 0;
  bool dry_run = false;
  bool keep_going = false;
  bool quiet = false;
  bool replace = false;
  std::string executor;  // empty: the recipe's execution.executor
  std::vector<std::int64_t> scenes;  // --scene, repeatable
  std::string until;                 // --until STAGE
  std::string force;                 // --force STAGE
  std::vector<std::string> sets;     // --set section.param=value, repeatable
};

// --scene, --until and --force as plan targets, checked against the plan
// before anything is written (an --until the campaign does not plan is
// bad input, not a half-registered run).
pipeline::RunTargets run_targets(const RunArguments& args, const pipeline::Recipe& recipe,
                                 const std::filesystem::path& store_dir) {
  const auto& registry = stages::default_registry();
  pipeline::RunTargets targets;
  if (!args.until.empty()) targets.until = resolve_stage_name(args.until, registry, "--until").spec().name;
  if (!args.force.empty()) targets.force = resolve_stage_name(args.force, registry, "--force").spec().name;
  if (!args.scenes.empty()) {
    targets.scenes =
        scenes_by_id(store_dir, recipe.campaign, pipeline::expand_scenes(recipe), args.scenes);
  }
  if (targets.any()) {
    const pipeline::Plan plan = pipeline::make_plan(recipe, registry);
    // Whether a forced stage is needed does not depend on what is stored
    // (it and all downstream of it count as absent), so nothing stored is
    // a fair test of the targets.
    pipeline::select_targets(plan, recipe, registry, std::vector<bool>(plan.nodes.size(), false),
                             targets);
  }
  return targets;
}

// Workers run the very file this process runs, through /proc/<pid>/exe:
// that link opens the orchestrator's own inode even after a rebuild has
// replaced the file on disk, so a relink during a long campaign neither
// fails later worker starts (the new file is briefly not executable) nor
// mixes two builds in one campaign. The link lives as long as this process,
// and the workers never outlive it (PDEATHSIG).
std::filesystem::path own_executable() {
  return std::filesystem::path("/proc") / std::to_string(::getpid()) / "exe";
}

// The name every Slurm job of the campaign carries (squeue --name finds
// them with one call): the campaign's name in the characters job names
// and comma-separated name lists take without quoting.
std::string slurm_job_name(const std::string& campaign) {
  std::string name = "ppipe-";
  for (const char c : campaign) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    name += plain ? c : '_';
    if (name.size() >= 64) break;
  }
  return name;
}

int print_dry_run(const pipeline::Recipe& recipe, const std::filesystem::path& store_dir,
                  const pipeline::RunTargets& targets) {
  // A dry run of a campaign that never ran is a plan of everything; it
  // says there is no store yet, and creates none.
  if (!std::filesystem::exists(store_dir / "FORMAT")) {
    std::fprintf(stderr, "ppipe: no store at %s yet; a run would create it\n", store_dir.c_str());
  }
  const auto report = pipeline::dry_run(recipe, stages::default_registry(), store_dir, targets);
  for (const auto& line : report.left_out) {
    std::printf("not run (not all its scenes are selected): %s\n", line.c_str());
  }
  std::printf("%s: %zu scenes, %zu stages: %zu cached, %zu to run%s\n", recipe.campaign.c_str(),
              report.scenes, report.stages, report.cached, report.to_run.size(),
              report.forced ? fmt::format(" ({} forced)", report.forced).c_str() : "");
  for (const auto& line : report.to_run) std::printf("would run: %s\n", line.c_str());
  return kExitOk;
}

int run(const RunArguments& args) {
  const auto started = std::chrono::steady_clock::now();
  // Validate before the store is touched: a bad recipe changes nothing.
  const auto recipe = pipeline::load_recipe(args.recipe, stages::default_registry(), args.sets);
  if (const char* site = std::getenv(lammps::kMpiLauncherVariable); site && *site) {
    const auto& known = lammps::mpi_launcher_settings();
    if (std::find(known.begin(), known.end(), site) == known.end()) {
      throw std::invalid_argument(std::string("$") + lammps::kMpiLauncherVariable +
                                  " must be auto, mpirun or srun, not '" + site + "'");
    }
  }
  pipeline::ExecutorKind kind = recipe.execution.executor;
  if (!args.executor.empty()) kind = *pipeline::executor_kind_from_name(args.executor);
  const std::filesystem::path store_dir =
      locate_store(args.store, args.recipe, StoreNeed::MayCreate);
  pipeline::check_campaign_owner(store_dir, recipe.campaign, recipe.file, args.replace);
  const pipeline::RunTargets targets = run_targets(args, recipe, store_dir);
  if (args.dry_run) return print_dry_run(recipe, store_dir, targets);
  std::unique_ptr<pipeline::SlurmCommandClient> slurm;
  if (kind == pipeline::ExecutorKind::Slurm) {
    slurm = std::make_unique<pipeline::SlurmCommandClient>();
    try {
      slurm->check_reachable();
    } catch (const pipeline::SlurmError& e) {
      throw std::invalid_argument(std::string("--executor slurm: ") + e.what() +
                                  " (is Slurm installed here, and SLURM_CONF set?)");
    }
  }
  auto workspace = pipeline::open_workspace(store_dir);
  // Held shared until this process ends: `ppipe gc` takes it exclusively,
  // so it never removes what this campaign is about to use. Waits while a
  // gc is under way (it is short).
  const store::FileLock campaign_running =
      store::FileLock::acquire_shared(workspace.store->store_lock_file());
  if (args.replace) {
    if (const auto retired = pipeline::retire_other_owner(store_dir, recipe.campaign, recipe.file)) {
      std::printf("campaign '%s' now belongs to %s; the objects of its earlier recipe are kept "
                  "until %s is deleted\n",
                  recipe.campaign.c_str(), recipe.file.c_str(), retired->c_str());
    }
  }
  lammps::pin_lammps_driver(store_dir / "bin");
  // The recipe's launcher reaches the stages (here or on a compute node)
  // through the environment; a site's own $PPIPE_MPI_LAUNCHER wins.
  if (const char* site = std::getenv(lammps::kMpiLauncherVariable);
      !recipe.execution.mpi_launcher.empty() && !(site && *site)) {
    ::setenv(lammps::kMpiLauncherVariable, recipe.execution.mpi_launcher.c_str(), 1);
  }
  auto printer = pipeline::StatusPrinter::for_stdout(args.quiet);
  pipeline::RunOptions options;
  options.keep_going = args.keep_going;
  options.targets = targets;
  std::unique_ptr<pipeline::Executor> executor;
  if (kind == pipeline::ExecutorKind::Slurm) {
    pipeline::SlurmSettings settings = recipe.execution.slurm;
    if (args.jobs > 0) settings.max_jobs_in_flight = args.jobs;
    options.retries = settings.retries;
    pipeline::SlurmExecutorConfig config;
    config.worker_binary = pipeline::pin_worker_binary(store_dir / "bin");
    config.job_name = slurm_job_name(recipe.campaign);
    config.submissions_dir = store_dir / "staging" / "slurm" / config.job_name;
    config.settings = settings;
    config.resources = [settings](const pipeline::Job& job) {
      return pipeline::resources_for_job(job, stages::default_registry(), settings);
    };
    config.report = [&printer](const std::string& line) { printer.info(line); };
    executor = std::make_unique<pipeline::SlurmExecutor>(*slurm, std::move(config));
  } else {
    const unsigned jobs =
        args.jobs > 0 ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
    executor = std::make_unique<pipeline::LocalExecutor>(own_executable(), jobs);
  }
  pipeline::install_interrupt_handlers();
  pipeline::Orchestrator orchestrator(recipe, stages::default_registry(), *workspace.store,
                                      *workspace.database, *executor, printer);
  const auto summary = orchestrator.run(options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::string line = fmt::format("ppipe: {} ran, {} cached, {} failed", summary.ran,
                                 summary.cached, summary.failed);
  if (summary.skipped) line += fmt::format(", {} skipped", summary.skipped);
  if (summary.stopped) line += fmt::format(", {} interrupted", summary.stopped);
  if (summary.not_started) line += fmt::format(", {} not started", summary.not_started);
  // The total the parts add up to: a cached stage is one the store already
  // held, never a failed one (docs/cli.md, "run").
  line += fmt::format(" ({} stages, {:.1f} s)", summary.stages, seconds);
  if (summary.forced) {
    line += fmt::format("; {} forced, {} of them unchanged", summary.forced, summary.unchanged);
  }
  if (summary.interrupted) line += "; interrupted: run the same command again to resume";
  std::printf("%s\n", line.c_str());
  return summary.exit_code();
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand(
      "run", "Run a campaign: plan it, run what the store lacks, record every result");
  command->add_option("recipe", args->recipe, "the recipe (YAML)")->required();
  command->add_option("--store", args->store,
                      "the store folder (default: $PPIPE_STORE, else .ppipe/ beside the recipe)");
  command->add_option("-j,--jobs", args->jobs,
                      "parallel stage slots (default: the number of cores); with Slurm, the "
                      "most jobs in flight (default: execution.max_jobs_in_flight)");
  command->add_flag("--dry-run", args->dry_run, "only plan: say what would run and what is cached");
  command->add_flag("-k,--keep-going", args->keep_going,
                    "after a failure, run everything that does not depend on it");
  command->add_flag("-q,--quiet", args->quiet, "print failures and the summary only");
  command->add_flag("--replace", args->replace,
                    "let this recipe take over a campaign name another recipe file ran");
  command->add_option("--executor", args->executor,
                      "where stages run: local (this machine) or slurm (sbatch from here); "
                      "default: the recipe's execution.executor, else local")
      ->check(CLI::IsMember({"local", "slurm"}));
  command->add_option("--scene", args->scenes,
                      "only what this scene needs (a scene id, as `ppipe status --scenes` lists; "
                      "repeatable); a stage over many scenes runs only if all of them are given")
      ->expected(1)
      ->take_all();
  command->add_option("--until", args->until,
                      "only the stages this stage needs, and it (a stage, its recipe section or "
                      "its output name)");
  command->add_option("--force", args->force,
                      "compute this stage and everything downstream of it again, even if stored "
                      "(for the selected scenes)");
  command->add_option("--set", args->sets,
                      "override a recipe value for this run, section.param=value (repeatable); "
                      "checked as the file is, and recorded as the campaign's recipe")
      ->expected(1)
      ->take_all();
  command->callback([args, &exit_code] {
    make_absolute(args->recipe);
    make_absolute(args->store);
    exit_code = guarded("run", [&] { return run(*args); });
  });
}

}  // namespace ppipe::cli
