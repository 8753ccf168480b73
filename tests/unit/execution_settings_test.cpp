// The recipe's `execution:` section: read, validated where it is written,
// kept out of every key; and the resources a stage asks Slurm for.
#include <gtest/gtest.h>

#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "pipeline/slurm/stage_resources.h"
#include "stages/registry.h"

namespace ppipe::pipeline {
namespace {

const std::string kBase =
    "campaign: c\n"
    "components:\n"
    "  - {name: a, density_kg_m3: 1000, mass_fraction: 1.0, mean_um: 10, std_um: 1}\n"
    "outputs: [place]\n";

Recipe parse(const std::string& execution) {
  return parse_recipe(kBase + execution, "r.yaml", stages::default_registry());
}

std::string error_of(const std::string& execution) {
  try {
    parse(execution);
  } catch (const RecipeError& e) {
    return e.what();
  }
  return "";
}

TEST(ExecutionSettings, DefaultsAreLocal) {
  const Recipe recipe = parse("");
  EXPECT_EQ(recipe.execution.executor, ExecutorKind::Local);
  EXPECT_EQ(recipe.execution.slurm.poll_seconds, 30.0);
  EXPECT_EQ(recipe.execution.slurm.retries, 3);
}

TEST(ExecutionSettings, EveryFieldIsRead) {
  const Recipe recipe = parse(
      "execution:\n"
      "  executor: slurm\n"
      "  partition: short\n"
      "  account: proj-1\n"
      "  qos: normal\n"
      "  sbatch_options: [\"--constraint=avx2\", \"--exclusive\"]\n"
      "  max_jobs_in_flight: 50\n"
      "  poll_seconds: 1\n"
      "  retries: 5\n"
      "  min_time_minutes: 5\n"
      "  stages:\n"
      "    compress: {cpus: 4, time_minutes: 240}\n");
  const SlurmSettings& s = recipe.execution.slurm;
  EXPECT_EQ(recipe.execution.executor, ExecutorKind::Slurm);
  EXPECT_EQ(s.partition, "short");
  EXPECT_EQ(s.account, "proj-1");
  EXPECT_EQ(s.qos, "normal");
  EXPECT_EQ(s.sbatch_options, (std::vector<std::string>{"--constraint=avx2", "--exclusive"}));
  EXPECT_EQ(s.max_jobs_in_flight, 50u);
  EXPECT_EQ(s.poll_seconds, 1.0);
  EXPECT_EQ(s.retries, 5);
  EXPECT_EQ(s.min_time_minutes, 5);
  EXPECT_EQ(*s.stages.at("compress").cpus, 4);
  EXPECT_EQ(*s.stages.at("compress").time_minutes, 240);
  EXPECT_FALSE(s.stages.at("compress").memory_mb);
}

TEST(ExecutionSettings, BadInputIsNamedWhereItIsWritten) {
  EXPECT_EQ(error_of("execution:\n  executer: slurm\n"),
            "r.yaml:6:3: unknown key 'executer' in 'execution' (did you mean 'executor'?)");
  EXPECT_NE(error_of("execution:\n  executor: pbs\n").find("r.yaml:6:13:"), std::string::npos);
  EXPECT_NE(error_of("execution:\n  poll_seconds: 0\n").find("r.yaml:6:17:"), std::string::npos);
  EXPECT_NE(error_of("execution:\n  partition: \"a,b\"\n").find("one Slurm name"),
            std::string::npos);
  EXPECT_NE(error_of("execution:\n  sbatch_options: [\"--array=0-3\"]\n")
                .find("r.yaml:6:20: ppipe sets --array itself"),
            std::string::npos);
  EXPECT_NE(error_of("execution:\n  sbatch_options: [\"--time=10\"]\n").find("own keys"),
            std::string::npos);
  EXPECT_NE(error_of("execution:\n  sbatch_options: \"--exclusive\"\n").find("must be a list"),
            std::string::npos);
  EXPECT_EQ(error_of("execution:\n  stages:\n    compres: {cpus: 2}\n"),
            "r.yaml:7:5: unknown stage 'compres' in execution.stages (did you mean 'compress'?)");
  EXPECT_NE(error_of("execution:\n  stages:\n    compress: {cpu: 2}\n").find("unknown key 'cpu'"),
            std::string::npos);
  EXPECT_NE(error_of("execution:\n  stages:\n    compress: {cpus: 0}\n").find("r.yaml:7:22:"),
            std::string::npos);
}

TEST(ExecutionSettings, NoneOfItEntersAKey) {
  const Plan local = make_plan(parse(""), stages::default_registry());
  const Plan slurm = make_plan(parse("execution: {executor: slurm, partition: p, stages: "
                                     "{place: {time_minutes: 600}}}\n"),
                               stages::default_registry());
  ASSERT_EQ(local.nodes.size(), slurm.nodes.size());
  for (std::size_t n = 0; n < local.nodes.size(); ++n) {
    EXPECT_EQ(local.nodes[n].key, slurm.nodes[n].key);
  }
}

TEST(StageResources, FromTheCostModelRoundedToFloorTimesAPowerOfTwo) {
  const auto& registry = stages::default_registry();
  SlurmSettings settings;  // factor 3, floor 10 min; memory factor 2, floor 1024 MB
  nlohmann::json params = {{"mpi_ranks", 1}};
  const auto& compress = registry.find("compress")->spec();
  // N = 10 000: 0.0113 N^1.24 = 1040 s, x 3 = 52 min -> 80 min (10 x 8).
  const ResourceRequest big = estimate_resources(compress, params, 10000, settings);
  EXPECT_EQ(big.cpus, 1);
  EXPECT_EQ(big.tasks, 1);
  EXPECT_EQ(big.time_minutes, 80);
  EXPECT_EQ(big.memory_mb, 1024);  // (256 + 20) MB x 2 = 552 MB: the floor
  // N = 500: 25 s: the floor.
  EXPECT_EQ(estimate_resources(compress, params, 500, settings).time_minutes, 10);
  // Two ranks halve the time and ask for two tasks (one core each).
  params["mpi_ranks"] = 2;
  const ResourceRequest two = estimate_resources(compress, params, 10000, settings);
  EXPECT_EQ(two.tasks, 2);
  EXPECT_EQ(two.cpus, 1);
  EXPECT_EQ(two.time_minutes, 40);
  // N = 1e6 particles: 2 GB x 2 -> 4.5 GB -> 8192 MB.
  EXPECT_EQ(estimate_resources(compress, params, 1e6, settings).memory_mb, 8192);
  // A stage without a cost model asks for the floors.
  const ResourceRequest place =
      estimate_resources(registry.find("place")->spec(), nlohmann::json::object(), 1e5, settings);
  EXPECT_EQ(place.time_minutes, 10);
  // The recipe's override wins.
  settings.stages["compress"].time_minutes = 7;
  EXPECT_EQ(estimate_resources(compress, params, 10000, settings).time_minutes, 7);
}

}  // namespace
}  // namespace ppipe::pipeline
