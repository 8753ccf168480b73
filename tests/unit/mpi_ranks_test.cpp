// MPI ranks per stage: the `auto` rule against a hand-computed table, the
// recipe's `mpi_ranks` values (integers, `auto`, bad ones with their
// location), the orchestrator choosing the count from the inputs' particles
// and the executor's limit, and what Slurm is asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "pipeline/in_process_executor.h"
#include "pipeline/job_ranks.h"
#include "pipeline/local_executor.h"
#include "pipeline/orchestrator.h"
#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "pipeline/slurm/slurm_client.h"
#include "pipeline/slurm/stage_resources.h"
#include "stages/lammps/lammps_stage_params.h"
#include "stages/registry.h"
#include "stages/stage_ranks.h"
#include "tests/support/temp_dir.h"

namespace ppipe::pipeline {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using stages::auto_ranks;
using stages::kNoRankLimit;
using stages::ranks_for;

TEST(AutoRanks, OneRankPerThousandParticles) {
  // floor(N / 1000), at least 1: the measured 2-rank gain at N = 2000 and
  // the break-even at N = 500 (docs/performance.md).
  const std::pair<double, int> table[] = {{0, 1},       {10, 1},     {500, 1},  {999, 1},
                                          {1999, 1},    {2000, 2},   {2999, 2}, {3000, 3},
                                          {10000, 10},  {15999, 15}};
  for (const auto& [n, ranks] : table) {
    EXPECT_EQ(auto_ranks(n, lammps::kParticlesPerRank, kNoRankLimit), ranks) << "N = " << n;
  }
}

TEST(AutoRanks, CappedByTheLimit) {
  EXPECT_EQ(auto_ranks(1.2e6, 1000, 16), 16);   // 1200 -> the default max_mpi_ranks
  EXPECT_EQ(auto_ranks(1.2e6, 1000, kNoRankLimit), 1200);
  EXPECT_EQ(auto_ranks(10000, 1000, 4), 4);      // -j 4
  EXPECT_EQ(auto_ranks(3000, 1000, 4), 3);       // below the cap: the rule
  EXPECT_EQ(auto_ranks(10000, 1000, 0), 1);      // a limit below one is one
  EXPECT_EQ(auto_ranks(10000, 0.0, 8), 1);       // a stage without a rule
}

TEST(AutoRanks, AnExplicitCountIsKeptAndOtherValuesRefused) {
  EXPECT_EQ(ranks_for(3, 100, 1000, 2), 3);  // asked for: not capped
  EXPECT_EQ(ranks_for(json("auto"), 5000, 1000, 2), 2);
  EXPECT_EQ(ranks_for(json("auto"), 5000, 1000, 8), 5);
  EXPECT_THROW(ranks_for(json("lots"), 5000, 1000, 8), stages::StageFailure);
  EXPECT_THROW(ranks_for(json(2.5), 5000, 1000, 8), stages::StageFailure);
}

// --- the recipe parameter ---------------------------------------------------

const std::string kLammpsRecipe =
    "campaign: c\n"
    "components:\n"
    "  - {name: a, density_kg_m3: 1000, mass_fraction: 1.0, mean_um: 10, std_um: 1}\n"
    "outputs: [compress]\n";

// Enough particles for a LAMMPS stage; after the lines under test, so that
// their line numbers stay put.
const std::string kEnough = "sampling: {target_n: 20}\n";

json compress_ranks(const std::string& extra) {
  const Recipe recipe =
      parse_recipe(kLammpsRecipe + extra + kEnough, "r.yaml", stages::default_registry());
  const Plan plan = make_plan(recipe, stages::default_registry());
  for (const auto& node : plan.nodes) {
    if (node.stage == "compress") return node.params.at("compression").at("mpi_ranks");
  }
  return json();
}

std::string error_of(const std::string& extra) {
  try {
    parse_recipe(kLammpsRecipe + extra, "r.yaml", stages::default_registry());
  } catch (const RecipeError& e) {
    return e.what();
  }
  return "";
}

TEST(MpiRanksParam, AutoByDefaultAnIntegerOrAutoWhenGiven) {
  EXPECT_EQ(compress_ranks(""), json("auto"));
  EXPECT_EQ(compress_ranks("compression:\n  mpi_ranks: 4\n"), json(4));
  EXPECT_EQ(compress_ranks("compression:\n  mpi_ranks: auto\n"), json("auto"));
  EXPECT_EQ(compress_ranks("compression:\n  mpi_ranks: \"auto\"\n"), json("auto"));
}

TEST(MpiRanksParam, BadValuesAreNamedWhereTheyAreWritten) {
  // Line 6 is "  mpi_ranks: ...", its value at column 14.
  EXPECT_EQ(error_of("compression:\n  mpi_ranks: lots\n"),
            "r.yaml:6:14: compression.mpi_ranks must be a whole number or 'auto' (got 'lots')");
  EXPECT_EQ(error_of("compression:\n  mpi_ranks: 2.5\n"),
            "r.yaml:6:14: compression.mpi_ranks must be a whole number or 'auto' (got '2.5')");
  EXPECT_EQ(error_of("compression:\n  mpi_ranks: Auto\n"),
            "r.yaml:6:14: compression.mpi_ranks must be a whole number or 'auto' (got 'Auto')");
  EXPECT_EQ(error_of("compression:\n  mpi_ranks: 0\n"),
            "r.yaml:6:14: compression.mpi_ranks must be >= 1 and <= 4096 (got 0)");
  EXPECT_EQ(error_of("adhesion:\n  mpi_ranks: [2]\n"),
            "r.yaml:6:14: adhesion.mpi_ranks must be a whole number or 'auto'");
}

TEST(MpiRanksParam, SweptValuesMayMixCountsAndAuto) {
  const Recipe recipe = parse_recipe(
      kLammpsRecipe + "sweep:\n  grid:\n    compression.mpi_ranks: [1, auto]\n" + kEnough, "r.yaml",
      stages::default_registry());
  const Plan plan = make_plan(recipe, stages::default_registry());
  std::set<std::string> keys;
  std::set<std::string> values;
  for (const auto& node : plan.nodes) {
    if (node.stage != "compress") continue;
    keys.insert(node.key);
    values.insert(node.params.at("compression").at("mpi_ranks").dump());
  }
  // The ranks are not in the key: both scenes share one compression (the
  // first scene's value runs it).
  EXPECT_EQ(keys.size(), 1u);
  EXPECT_EQ(values, (std::set<std::string>{"1"}));
  EXPECT_NE(error_of("sweep:\n  grid:\n    compression.mpi_ranks: [1, many]\n")
                .find("compression.mpi_ranks must be a whole number or 'auto' (got 'many')"),
            std::string::npos);
}

TEST(MpiRanksParam, TheSchemaSaysIntegerOrAuto) {
  const auto& spec = stages::default_registry().find("adhere")->spec();
  for (const auto& p : spec.params) {
    if (p.name != "mpi_ranks") continue;
    EXPECT_EQ(p.default_value, json("auto"));
    EXPECT_EQ(p.words, (std::vector<std::string>{"auto"}));
    EXPECT_FALSE(p.affects_result);
  }
  EXPECT_EQ(spec.cost.particles_per_rank, 1000.0);
}

// --- execution settings -----------------------------------------------------

TEST(MpiExecutionSettings, MaxRanksAndLauncherAreRead) {
  const Recipe plain =
      parse_recipe(kLammpsRecipe + kEnough, "r.yaml", stages::default_registry());
  EXPECT_EQ(plain.execution.max_mpi_ranks, 16);
  EXPECT_EQ(plain.execution.mpi_launcher, "");
  const Recipe set = parse_recipe(kLammpsRecipe + "execution:\n  max_mpi_ranks: 64\n"
                                                  "  mpi_launcher: srun\n" + kEnough,
                                  "r.yaml", stages::default_registry());
  EXPECT_EQ(set.execution.max_mpi_ranks, 64);
  EXPECT_EQ(set.execution.mpi_launcher, "srun");
  EXPECT_EQ(error_of("execution:\n  mpi_launcher: mpiexec\n"),
            "r.yaml:6:17: execution.mpi_launcher must be one of auto, mpirun, srun (got "
            "'mpiexec')");
  EXPECT_NE(error_of("execution:\n  max_mpi_ranks: 0\n").find("r.yaml:6:18:"), std::string::npos);
}

// --- the orchestrator's choice ----------------------------------------------

// "make" reports n_total = its parameter n; "mpi" (input make, ranks
// parameter "ranks", default auto, one rank per 1000 particles) reports
// the ranks it was given as a scalar.
class MakeStage final : public stages::Stage {
 public:
  MakeStage() {
    spec_.name = "make";
    spec_.section = "making";
    spec_.params = {{.name = "n", .type = stages::ParamType::Int, .default_value = 100}};
    spec_.provides = {"make"};
  }
  const stages::StageSpec& spec() const override { return spec_; }
  stages::StageResult run(const stages::StageContext& context) const override {
    stages::StageResult result;
    result.add("n_total", context.params.at("making").at("n").get<double>(), "particles");
    return result;
  }

 private:
  stages::StageSpec spec_;
};

class MpiStage final : public stages::Stage {
 public:
  MpiStage() {
    spec_.name = "mpi";
    spec_.section = "parallel";
    spec_.params = {{.name = "ranks",
                     .type = stages::ParamType::Int,
                     .default_value = "auto",
                     .min = 1.0,
                     .words = {"auto"},
                     .affects_result = false}};
    spec_.inputs = {"make"};
    spec_.provides = {"mpi"};
    spec_.cost.ranks_param = "ranks";
    spec_.cost.particles_per_rank = 1000.0;
  }
  const stages::StageSpec& spec() const override { return spec_; }
  stages::StageResult run(const stages::StageContext& context) const override {
    stages::StageResult result;
    result.add("ranks_given", context.params.at("parallel").at("ranks").get<double>());
    return result;
  }

 private:
  stages::StageSpec spec_;
};

// An in-process executor with a rank limit and a local executor's slot
// count (a K-core job takes K).
class LimitedExecutor final : public Executor {
 public:
  LimitedExecutor(const stages::StageRegistry& registry, int limit)
      : inner_(registry, 64), limit_(limit) {}
  std::size_t capacity() const override { return 64; }
  std::size_t running() const override { return inner_.running(); }
  std::size_t slots_for(const Job& job) const override {
    return static_cast<std::size_t>(std::max(1, job.cores));
  }
  int rank_limit(const std::string&) const override { return limit_; }
  void start(const Job& job) override { inner_.start(job); }
  std::optional<JobOutcome> wait_for_one(std::chrono::milliseconds t) override {
    return inner_.wait_for_one(t);
  }
  void cancel_all() override { inner_.cancel_all(); }
  const std::vector<Job>& started() const { return inner_.started(); }

 private:
  InProcessExecutor inner_;
  int limit_;
};

struct MpiRun {
  int cores = 0;         // of the mpi job
  double given = 0;      // the ranks the stage saw
  std::string key;
};

MpiRun run_mpi_campaign(const fs::path& dir, const std::string& extra, int limit) {
  stages::StageRegistry registry;
  registry.add(std::make_unique<MakeStage>());
  registry.add(std::make_unique<MpiStage>());
  const Recipe recipe = parse_recipe(
      "campaign: ranks\ncomponents:\n"
      "  - {name: a, density_kg_m3: 1000, mass_fraction: 1.0, mean_um: 10, std_um: 1}\n"
      "outputs: [mpi]\n" + extra,
      (dir / "r.yaml").string(), registry);
  store::ContentStore store(dir / "store");
  ResultsDatabase database(store.database_path(), registry);
  LimitedExecutor executor(registry, limit);
  StatusPrinter printer(stdout, false, /*quiet=*/true);
  Orchestrator orchestrator(recipe, registry, store, database, executor, printer);
  const RunSummary summary = orchestrator.run({});
  EXPECT_EQ(summary.failed, 0u);
  MpiRun run;
  for (const Job& job : executor.started()) {
    if (job.stage != "mpi") continue;
    run.cores = job.cores;
    run.key = job.key;
    EXPECT_EQ(executor.slots_for(job), static_cast<std::size_t>(job.cores));
  }
  auto query = database.connection().prepare(
      "SELECT value FROM results WHERE stage = 'mpi' AND name = 'ranks_given'");
  if (query.step()) run.given = query.column_double(0);
  return run;
}

TEST(OrchestratorRanks, AutoFollowsTheInputsParticlesAndTheLimits) {
  testing::TempDir dir;
  // N = 2500: 2 ranks; the stage gets the count in place of `auto`.
  const MpiRun two = run_mpi_campaign(dir.path() / "a", "making: {n: 2500}\n", 8);
  EXPECT_EQ(two.cores, 2);
  EXPECT_EQ(two.given, 2.0);
  // N = 7000 under a 3-slot executor: 3.
  const MpiRun capped = run_mpi_campaign(dir.path() / "b", "making: {n: 7000}\n", 3);
  EXPECT_EQ(capped.cores, 3);
  EXPECT_EQ(capped.given, 3.0);
  // ... and under the recipe's maximum.
  const MpiRun site =
      run_mpi_campaign(dir.path() / "c", "making: {n: 7000}\nexecution: {max_mpi_ranks: 2}\n", 8);
  EXPECT_EQ(site.cores, 2);
  // N = 500: one rank.
  EXPECT_EQ(run_mpi_campaign(dir.path() / "d", "making: {n: 500}\n", 8).cores, 1);
  // An explicit count is what was asked for, limits or not.
  const MpiRun asked =
      run_mpi_campaign(dir.path() / "e", "making: {n: 500}\nparallel: {ranks: 5}\n", 3);
  EXPECT_EQ(asked.cores, 5);
  EXPECT_EQ(asked.given, 5.0);
  // The count is never part of the key.
  const MpiRun one = run_mpi_campaign(dir.path() / "f", "making: {n: 7000}\n", 1);
  EXPECT_EQ(one.cores, 1);
  EXPECT_EQ(one.key, capped.key);
}

TEST(OrchestratorRanks, TheLocalExecutorLimitsAutoToItsSlots) {
  EXPECT_EQ(LocalExecutor("/bin/true", 4).rank_limit("compress"), 4);
  EXPECT_EQ(LocalExecutor("/bin/true", 1).rank_limit("compress"), 1);
  Job three{"k", "compress", "/nonexistent", "d"};
  three.cores = 3;
  EXPECT_EQ(LocalExecutor("/bin/true", 4).slots_for(three), 3u);
}

TEST(OrchestratorRanks, ParticlesComeFromTheInputsResults) {
  testing::TempDir dir;
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  fs::create_directories(a);
  fs::create_directories(b);
  std::ofstream(a / "result.json") << R"({"scalars": [{"name": "n_total", "value": 1500}]})";
  std::ofstream(b / "result.json") << R"({"scalars": [{"name": "phi", "value": 0.6}]})";
  EXPECT_EQ(particles_of_inputs({a, b}), 1500.0);
  EXPECT_EQ(particles_of_inputs({b, dir.path() / "missing"}), 0.0);
}

// --- what Slurm is asked for ------------------------------------------------

TEST(SlurmRanks, AnMpiStageAsksForOneTaskPerRank) {
  const auto& compress = stages::default_registry().find("compress")->spec();
  SlurmSettings settings;
  // Resolved by the orchestrator: 2 ranks -> 2 tasks of 1 cpu.
  ResourceRequest two = estimate_resources(compress, {{"mpi_ranks", 2}}, 10000, settings);
  EXPECT_EQ(two.tasks, 2);
  EXPECT_EQ(two.cpus, 1);
  // Unresolved auto at N = 5000: 5, or the stage's job size.
  EXPECT_EQ(estimate_resources(compress, {{"mpi_ranks", "auto"}}, 5000, settings).tasks, 5);
  settings.stages["compress"].cpus = 2;
  EXPECT_EQ(estimate_resources(compress, {{"mpi_ranks", "auto"}}, 5000, settings).tasks, 2);
  // An explicit count is not cut down by it; the cpus override is for
  // stages without MPI.
  const ResourceRequest three = estimate_resources(compress, {{"mpi_ranks", 3}}, 5000, settings);
  EXPECT_EQ(three.tasks, 3);
  EXPECT_EQ(three.cpus, 1);
  settings.stages["tessellate"].cpus = 4;
  const ResourceRequest tess = estimate_resources(
      stages::default_registry().find("tessellate")->spec(), json::object(), 5000, settings);
  EXPECT_EQ(tess.tasks, 1);
  EXPECT_EQ(tess.cpus, 4);

  ArraySubmission submission;
  submission.script = "/s/job.sh";
  submission.job_name = "ppipe-c";
  submission.log_pattern = "/s/task-%a.log";
  submission.tasks = 3;
  submission.resources = two;
  const auto args = sbatch_arguments(submission);
  EXPECT_NE(std::find(args.begin(), args.end(), "--ntasks=2"), args.end());
  EXPECT_NE(std::find(args.begin(), args.end(), "--cpus-per-task=1"), args.end());
}

}  // namespace
}  // namespace ppipe::pipeline
